# Hand-written corpus A: single-task instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and CONTRACT.md section 1b.
- id: ha-0176
  text: "Could you bring me a glass of water, please?"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a glass of water"
- id: ha-0177
  text: "it's freezing in here, would you mind closing the bedroom window"
  tasks:
    - "closing closing s | theme=the bedroom window"
  note: "context clause then a polite request"
- id: ha-0178
  text: "Go to the kitchen."
  tasks:
    - "motion Go s | goal=to the kitchen"
- id: ha-0179
  text: "can you turn the tv on for the kids"
  tasks:
    - "switching turn s | theme=the tv | state=on | beneficiary=for the kids"
- id: ha-0180
  text: "I'd like you to find my reading glasses when you get a chance."
  tasks:
    - "searching find s | theme=my reading glasses"
  note: "when you get a chance is politeness, not a condition"
- id: ha-0181
  text: "Please open the fridge door."
  tasks:
    - "opening open s | theme=the fridge door"
- id: ha-0182
  text: "Hand Anna the remote control."
  tasks:
    - "bringing Hand s | beneficiary=Anna | theme=the remote control"
- id: ha-0183
  text: "Could you put the apple on the kitchen table?"
  tasks:
    - "placing put s | theme=the apple | goal=on the kitchen table"
- id: ha-0184
  text: "Switch the hallway light off, would you?"
  tasks:
    - "switching Switch s | theme=the hallway light | state=off"
- id: ha-0185
  text: "pick up the pen from the floor"
  tasks:
    - "taking pick s | theme=the pen | source=from the floor"
- id: ha-0186
  text: "Is the oven still on?"
  tasks:
    - "check_state Is s | theme=the oven | state=on"
  note: "a question alone is a state test with no dependents"
- id: ha-0187
  text: "Would you be so kind as to shut the front door"
  tasks:
    - "closing shut s | theme=the front door"
  note: "the copula in a politeness formula is not a task"
- id: ha-0188
  text: "Come here please."
  tasks:
    - "motion Come s | goal=here"
- id: ha-0189
  text: "Grandma is cold, can you fetch her a blanket from the wardrobe?"
  tasks:
    - "bringing fetch s | beneficiary=her | theme=a blanket | source=from the wardrobe"
  note: "statement of fact gives context only"
- id: ha-0190
  text: "Search the bedroom for my phone charger."
  tasks:
    - "searching Search s | location=the bedroom | theme=my phone charger"
- id: ha-0191
  text: "I need you to take the rubbish out to the bin in the garden."
  tasks:
    - "bringing take s | theme=the rubbish | goal=to the bin in the garden"
  note: "take to a place is bringing"
- id: ha-0192
  text: "Could you check whether the back door is locked?"
  tasks:
    - "check_state check s | theme=the back door | state=locked"
- id: ha-0193
  text: "Drop the keys in the bowl on the shoe rack."
  tasks:
    - "placing Drop s | theme=the keys | goal=in the bowl on the shoe rack"
- id: ha-0194
  text: "head over to the living room"
  tasks:
    - "motion head s | goal=to the living room"
- id: ha-0195
  text: "Please power up the laptop on my desk."
  tasks:
    - "switching power s | state=up | theme=the laptop on my desk"
- id: ha-0196
  text: "Can you grab the milk out of the fridge?"
  tasks:
    - "taking grab s | theme=the milk | source=out of the fridge"
- id: ha-0197
  text: "Open the blinds in the lounge, it's such a nice day."
  tasks:
    - "opening Open s | theme=the blinds | location=in the lounge"
- id: ha-0198
  text: "Would you get Tom his book? It's on the bookshelf."
  tasks:
    - "bringing get s | beneficiary=Tom | theme=his book"
  note: "plain statement of where it is: context"
- id: ha-0199
  text: "Look for the cat's toy under the sofa."
  tasks:
    - "searching Look s | theme=the cat's toy | location=under the sofa"
- id: ha-0200
  text: "stop the fan, it's too noisy"
  tasks:
    - "switching stop s | theme=the fan"
- id: ha-0201
  text: "Set the book down on the bedside table."
  tasks:
    - "placing Set s | theme=the book | goal=on the bedside table"
- id: ha-0202
  text: "Luis wants his coffee. Could you carry the mug over to him?"
  tasks:
    - "bringing carry s | theme=the mug | beneficiary=to him"
- id: ha-0203
  text: "Please close the cupboard, someone left it open again."
  tasks:
    - "closing close s | theme=the cupboard"
  note: "left it open is context"
- id: ha-0204
  text: "Walk to the bathroom."
  tasks:
    - "motion Walk s | goal=to the bathroom"
- id: ha-0205
  text: "Could you locate my keys? I can't remember where I put them."
  tasks:
    - "searching locate s | theme=my keys"
  note: "put in a context clause is not a task"
- id: ha-0206
  text: "Give the towel to Priya."
  tasks:
    - "bringing Give s | theme=the towel | beneficiary=to Priya"
- id: ha-0207
  text: "turn off the radio in the kitchen pls"
  tasks:
    - "switching turn s | state=off | theme=the radio | location=in the kitchen"
- id: ha-0208
  text: "Take the book off the shelf."
  tasks:
    - "taking Take s | theme=the book | source=off the shelf"
- id: ha-0209
  text: "Can you see if the kettle is hot?"
  tasks:
    - "check_state see s | theme=the kettle | state=hot"
- id: ha-0210
  text: "I'd love a cup of coffee, could you bring me a cup in the lounge?"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a cup | goal=in the lounge"
  note: "the first clause states a wish without a task verb"
