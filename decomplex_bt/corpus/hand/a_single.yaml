# Hand-written corpus A: single-task instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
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
    - "switching power s | state=up | theme=the laptop | location=on my desk"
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
- id: ha-0211
  text: "Move a bit to the left."
  tasks:
    - "motion Move s | direction=to the left"
- id: ha-0212
  text: "would you switch on the lamp next to my bed"
  tasks:
    - "switching switch s | state=on | theme=the lamp | location=next to my bed"
- id: ha-0213
  text: "Please deliver these letters to dad in his study."
  tasks:
    - "bringing deliver s | theme=these letters | beneficiary=to dad | goal=in his study"
- id: ha-0214
  text: "Could you leave the towel on the bathroom shelf?"
  tasks:
    - "placing leave s | theme=the towel | goal=on the bathroom shelf"
- id: ha-0215
  text: "Collect the toys from the living room floor, the kids are done playing."
  tasks:
    - "taking Collect s | theme=the toys | source=from the living room floor"
- id: ha-0216
  text: "Open the medicine cabinet for grandma."
  tasks:
    - "opening Open s | theme=the medicine cabinet | beneficiary=for grandma"
- id: ha-0217
  text: "Shut the wardrobe."
  tasks:
    - "closing Shut s | theme=the wardrobe"
- id: ha-0218
  text: "can you find the tv remote, i lost it somewhere in the living room"
  tasks:
    - "searching find s | theme=the tv remote"
  note: "lower case; the loss is context"
- id: ha-0219
  text: "Are the lights in the hallway off?"
  tasks:
    - "check_state Are s | theme=the lights in the hallway | state=off"
- id: ha-0220
  text: "Get me my spectacles, I can't read this."
  tasks:
    - "bringing Get s | beneficiary=me | theme=my spectacles"
- id: ha-0221
  text: "Turn around."
  tasks:
    - "motion Turn s | direction=around"
- id: ha-0222
  text: "Start the washing machine, the clothes are already in it."
  tasks:
    - "switching Start s | theme=the washing machine"
- id: ha-0223
  text: "Put my phone on the charger on the desk, thank you!"
  tasks:
    - "placing Put s | theme=my phone | goal=on the charger on the desk"
- id: ha-0224
  text: "Could you go and wait for me in the hallway?"
  tasks:
    - "motion go s | goal=in the hallway"
  note: "waiting is not a task type"
- id: ha-0225
  text: "Bring the laptop from the desk to the kitchen table."
  tasks:
    - "bringing Bring s | theme=the laptop | source=from the desk | goal=to the kitchen table"
- id: ha-0226
  text: "Would you mind checking the wardrobe for my blue jumper?"
  tasks:
    - "searching checking s | location=the wardrobe | theme=my blue jumper"
- id: ha-0227
  text: "Please close the kitchen drawer, I keep bumping into it."
  tasks:
    - "closing close s | theme=the kitchen drawer"
- id: ha-0228
  text: "Grab a towel for me"
  tasks:
    - "bringing Grab s | theme=a towel | beneficiary=for me"
  note: "grab for a person is bringing"
- id: ha-0229
  text: "Drive over to the garage."
  tasks:
    - "motion Drive s | goal=to the garage"
- id: ha-0230
  text: "Switch the fan on, its really hot today."
  tasks:
    - "switching Switch s | theme=the fan | state=on"
  note: "typo its in a context clause"
- id: ha-0231
  text: "Could you place the pills next to grandma's bed?"
  tasks:
    - "placing place s | theme=the pills | goal=next to grandma's bed"
- id: ha-0232
  text: "Verify that the front door is closed."
  tasks:
    - "check_state Verify s | theme=the front door | state=closed"
- id: ha-0233
  text: "take the water bottle off the counter"
  tasks:
    - "taking take s | theme=the water bottle | source=off the counter"
- id: ha-0234
  text: "The kids want to watch cartoons, turn the tv on please."
  tasks:
    - "switching turn s | theme=the tv | state=on"
- id: ha-0235
  text: "Can you please open the window in the bathroom, it's steamy in there."
  tasks:
    - "opening open s | theme=the window | location=in the bathroom"
- id: ha-0236
  text: "Fetch the newspaper from the front door."
  tasks:
    - "bringing Fetch s | theme=the newspaper | source=from the front door"
- id: ha-0237
  text: "Look around the lounge for my earrings."
  tasks:
    - "searching Look s | location=around the lounge | theme=my earrings"
- id: ha-0238
  text: "please stick this note on the fridge"
  tasks:
    - "placing stick s | theme=this note | goal=on the fridge"
- id: ha-0239
  text: "Come to the bedroom when you're free."
  tasks:
    - "motion Come s | goal=to the bedroom"
  note: "when you're free is politeness, not a condition"
- id: ha-0240
  text: "Can you check whether the milk in the fridge is still good?"
  tasks:
    - "check_state check s | theme=the milk | location=in the fridge | state=good"
- id: ha-0241
  text: "Give me the phone, it's ringing!"
  tasks:
    - "bringing Give s | beneficiary=me | theme=the phone"
- id: ha-0242
  text: "Please switch off everything in the living room."
  tasks:
    - "switching switch s | state=off | theme=everything | location=in the living room"
- id: ha-0243
  text: "Go back to where you started."
  tasks:
    - "motion Go s | goal=to where you started"
- id: ha-0244
  text: "Could you put the juice back in the fridge, somebody left it out."
  tasks:
    - "placing put s | theme=the juice | goal=in the fridge"
- id: ha-0245
  text: "Hand me the scissors from the kitchen drawer."
  tasks:
    - "bringing Hand s | beneficiary=me | theme=the scissors | source=from the kitchen drawer"
