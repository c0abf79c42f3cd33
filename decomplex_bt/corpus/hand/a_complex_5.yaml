# Hand-written corpus A, part 5: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0246
  text: "I believe the scissors are in the kitchen drawer. Could you open the drawer, take them out and give them to Priya? And close the drawer after."
  tasks:
    - "check_state are c | theme=the scissors | location=in the kitchen drawer"
    - "opening open dp | theme=the drawer"
    - "taking take dp | theme=them->the scissors"
    - "bringing give dp | theme=them->the scissors | beneficiary=to Priya"
    - "closing close s | theme=the drawer"
  note: "I believe hedge, three dependents, then a sequential task"
- id: ha-0247
  text: "switch the lamp off unless Anna is still reading in bed"
  tasks:
    - "switching switch dn | theme=the lamp | state=off"
    - "check_state is c | theme=Anna | state=reading | location=in bed"
  note: "unless after the dependent"
- id: ha-0248
  text: "Can you run to the kitchen and check if the coffee is ready? If it is, bring me a cup, and if it is not, just come back."
  tasks:
    - "motion run s | goal=to the kitchen"
    - "check_state check c | theme=the coffee | state=ready"
    - "check_state is@2 c | theme=it->the coffee"
    - "bringing bring dp | beneficiary=me | theme=a cup"
    - "check_state is c | theme=it->the coffee"
    - "motion come dn"
  note: "run as motion; both branches restated"
- id: ha-0249
  text: "Take the apple off the counter. If the fridge is full, leave it in the fruit bowl, otherwise put it in the fridge."
  tasks:
    - "taking Take s | theme=the apple | source=off the counter"
    - "check_state is c | theme=the fridge | state=full"
    - "placing leave dp | theme=it->the apple | goal=in the fruit bowl"
    - "placing put dn | theme=it->the apple | goal=in the fridge"
- id: ha-0250
  text: "Would you go to the bedroom and look for Tom's charger, it could be under the bed. If you find it, bring it to him in the kitchen, if not dont worry."
  tasks:
    - "motion go s | goal=to the bedroom"
    - "searching look c | theme=Tom's charger"
    - "check_state be c | theme=it->Tom's charger | location=under the bed"
    - "searching find c | theme=it->Tom's charger"
    - "bringing bring dp | theme=it->Tom's charger | beneficiary=to him | goal=in the kitchen"
  note: "hedge inside a search; if not dont worry carries no task"
- id: ha-0251
  text: "Go to the hallway, pick up the shoes lying by the door and put them on the shoe rack, then shut the front door and switch off the hallway light."
  tasks:
    - "motion Go s | goal=to the hallway"
    - "taking pick s | theme=the shoes lying by the door"
    - "placing put s | theme=them->the shoes lying by the door | goal=on the shoe rack"
    - "closing shut s | theme=the front door"
    - "switching switch s | state=off | theme=the hallway light"
- id: ha-0252
  text: "If the laptop on the desk is still on, shut it down; if it's off already, close the lid and bring it to me."
  tasks:
    - "check_state is c | theme=the laptop | location=on the desk | state=on"
    - "switching shut dp | theme=it->the laptop | state=down"
    - "check_state 's c | theme=it->the laptop | state=off"
    - "closing close dp | theme=the lid"
    - "bringing bring dp | theme=it->the laptop | beneficiary=to me"
- id: ha-0253
  text: "Provided the kids are in bed, switch off the tv and the lights in the living room, and lock the front door."
  tasks:
    - "check_state are c | theme=the kids | location=in bed"
    - "switching switch dp | state=off | theme=the tv and the lights in the living room"
  note: "locking is not a task type"
- id: ha-0254
  text: "Hi! I'm home. Could you bring me my slippers from the bedroom and a glass of juice from the fridge"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my slippers | source=from the bedroom"
  note: "the second object shares the verb"
- id: ha-0255
  text: "search the garden for the kids ball and if you find it bring it inside, if you can't find it check the garage and if that fails never mind"
  tasks:
    - "searching search c | location=the garden | theme=the kids ball"
    - "searching find c | theme=it->the kids ball"
    - "bringing bring dp | theme=it@2->the kids ball | goal=inside"
    - "searching find c | theme=it->the kids ball"
    - "searching check dn | location=the garage"
  note: "run-on without punctuation; and if that fails"
- id: ha-0256
  text: "Once you've closed the windows, turn on the heating and then come and find me in the living room."
  tasks:
    - "closing closed s | theme=the windows"
    - "switching turn s | state=on | theme=the heating"
    - "motion come s"
    - "searching find s | theme=me | location=in the living room"
- id: ha-0257
  text: "The pills should be in the medicine cabinet, else check the bedside table. Bring them to grandma with a glass of water."
  tasks:
    - "check_state be c | theme=The pills | location=in the medicine cabinet"
    - "searching check dn | location=the bedside table"
    - "bringing Bring s | theme=them->The pills | beneficiary=to grandma"
  note: "else"
- id: ha-0258
  text: "Could you please fetch the book from the bookshelf for Tom and if he's asleep put it on his bedside table instead"
  tasks:
    - "bringing fetch dn | theme=the book | source=from the bookshelf | beneficiary=for Tom"
    - "check_state 's c | theme=he | state=asleep"
    - "placing put dp | theme=it->the book | goal=on his bedside table"
  note: "instead: the first task is what happens when the condition fails"
- id: ha-0259
  text: "Is the bathroom free? If yes, take the towel there, hang it up and switch the fan on."
  tasks:
    - "check_state Is c | theme=the bathroom | state=free"
    - "bringing take dp | theme=the towel | goal=there->the bathroom"
    - "switching switch dp | theme=the fan | state=on"
  note: "hanging is not a task type"
- id: ha-0260
  text: "When you have a minute, could you go check whether the fridge door is shut properly? If it is not, shut it."
  tasks:
    - "motion go s"
    - "check_state check c | theme=the fridge door | state=shut"
    - "check_state is@2 c | theme=it->the fridge door"
    - "closing shut dn | theme=it->the fridge door"
  note: "when you have a minute is politeness; go check"
- id: ha-0261
  text: "Mom's reading glasses might be on the sofa. Can you take them to her? She's in the kitchen."
  tasks:
    - "check_state be c | theme=Mom's reading glasses | location=on the sofa"
    - "bringing take dp | theme=them->Mom's reading glasses | beneficiary=to her"
  note: "hedge, implicit dependency, trailing context"
- id: ha-0262
  text: "Turn left, go straight down the hallway and stop at the front door."
  tasks:
    - "motion Turn s | direction=left"
    - "motion go s | direction=straight | path=down the hallway"
    - "motion stop s | goal=at the front door"
  note: "stop as motion, not switching"
- id: ha-0263
  text: "Could you check that the stove is off? If it is not, switch it off. Then see if the oven is off as well."
  tasks:
    - "check_state check c | theme=the stove | state=off"
    - "check_state is@2 c | theme=it->the stove"
    - "switching switch dn | theme=it->the stove | state=off"
    - "check_state see s | theme=the oven | state=off"
  note: "a final test with no dependents is sequential"
- id: ha-0264
  text: "Please bring the phone to Tom as long as he is awake, otherwise put it on the charger in the hallway."
  tasks:
    - "bringing bring dp | theme=the phone | beneficiary=to Tom"
    - "check_state is c | theme=he | state=awake"
    - "placing put dn | theme=it->the phone | goal=on the charger in the hallway"
- id: ha-0265
  text: "open the front door, the delivery guy is here. take the parcel from him and put it on the kitchen table"
  tasks:
    - "opening open s | theme=the front door"
    - "taking take s | theme=the parcel | source=from him"
    - "placing put s | theme=it->the parcel | goal=on the kitchen table"
- id: ha-0266
  text: "If grandma's glasses are not on her nightstand, look on the bathroom shelf. When you find them bring them over."
  tasks:
    - "check_state are c | theme=grandma's glasses | location=on her nightstand"
    - "searching look dn | location=on the bathroom shelf"
    - "searching find c | theme=them->grandma's glasses"
    - "bringing bring dp | theme=them@2->grandma's glasses"
- id: ha-0267
  text: "I'd like the radio on while I cook. Switch it on and then go and close the window, it's too cold."
  tasks:
    - "switching Switch s | theme=it | state=on"
    - "motion go s"
    - "closing close s | theme=the window"
- id: ha-0268
  text: "As long as there are clean towels in the wardrobe, bring two to the bathroom. If there are not any, check the laundry basket."
  tasks:
    - "check_state are c | theme=clean towels | location=in the wardrobe"
    - "bringing bring dp | theme=two->clean towels | goal=to the bathroom"
    - "check_state are c | theme=any->clean towels"
    - "searching check dn | location=the laundry basket"
  note: "as long as; restated existential test merges"
- id: ha-0269
  text: "Head to the bedroom, and if the bed lamp is off, turn it on; then fetch my book from the desk and bring it to me there."
  tasks:
    - "motion Head s | goal=to the bedroom"
    - "check_state is c | theme=the bed lamp | state=off"
    - "switching turn dp | theme=it->the bed lamp | state=on"
    - "bringing fetch s | theme=my book | source=from the desk"
    - "bringing bring s | theme=it->my book | beneficiary=to me | goal=there->to the bedroom"
- id: ha-0270
  text: "The fridge may be open, Luis was just in the kitchen. If so, close it and check that the milk is inside."
  tasks:
    - "check_state be c | theme=The fridge | state=open"
    - "closing close dp | theme=it->The fridge"
    - "check_state check dp | theme=the milk | location=inside"
  note: "a test as a dependent task"
- id: ha-0271
  text: "Open the cupboard if it is closed and get me a mug."
  tasks:
    - "opening Open dp | theme=the cupboard"
    - "check_state is c | theme=it->the cupboard | state=closed"
    - "bringing get s | beneficiary=me | theme=a mug"
  note: "condition after its dependent, then a sequential task"
- id: ha-0272
  text: "Could you take the milk to the kitchen? It should go in the fridge. If the fridge is locked, put it on the counter."
  tasks:
    - "bringing take s | theme=the milk | goal=to the kitchen"
    - "check_state is c | theme=the fridge | state=locked"
    - "placing put dp | theme=it->the milk | goal=on the counter"
  note: "should go is an instruction, not a hedge about the world"
- id: ha-0273
  text: "The remote is somewhere in the living room. Look for it and switch off the tv with it, and if you can't find it, switch the tv off by hand."
  tasks:
    - "searching Look c | theme=it"
    - "switching switch dp | state=off | theme=the tv"
    - "searching find c | theme=it"
    - "switching switch dn | theme=the tv | state=off"
  note: "plain statement gives context; the later failure clause makes the look conditional"
- id: ha-0274
  text: "Bring me the towel from the bathroom, and if you can't find it there, then bring me one from the wardrobe."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the towel | source=from the bathroom"
    - "searching find c | theme=it->the towel | location=there->from the bathroom"
    - "bringing bring dn | beneficiary=me | theme=one->the towel | source=from the wardrobe"
  note: "restated failure clause after a bringing task"
- id: ha-0275
  text: "Maybe the kids are playing in the garden. If they are, open the back door for them."
  tasks:
    - "check_state are c | theme=the kids | location=in the garden"
    - "check_state are c | theme=they->the kids"
    - "opening open dp | theme=the back door | beneficiary=for them->the kids"
  note: "maybe hedge, restated positive condition"
- id: ha-0276
  text: "Get the keys from the shoe rack, give them to dad, and then go back to the kitchen and turn off the kettle if it is still on."
  tasks:
    - "taking Get s | theme=the keys | source=from the shoe rack"
    - "bringing give s | theme=them->the keys | beneficiary=to dad"
    - "motion go s | goal=to the kitchen"
    - "switching turn dp | state=off | theme=the kettle"
    - "check_state is c | theme=it->the kettle | state=on"
- id: ha-0277
  text: "Check if the laptop is charged. If it is, bring it to Priya, she needs it for a meeting. If it is not charged, plug it in and tell her."
  tasks:
    - "check_state Check c | theme=the laptop | state=charged"
    - "check_state is@2 c | theme=it->the laptop"
    - "bringing bring dp | theme=it->the laptop | beneficiary=to Priya"
    - "check_state is c | theme=it->the laptop | state=charged"
  note: "the else branch has no task type; both restated tests merge"
- id: ha-0278
  text: "pls shut the bedroom window and the wardrobe, then switch the fan off and go to the living room"
  tasks:
    - "closing shut s | theme=the bedroom window and the wardrobe"
    - "switching switch s | theme=the fan | state=off"
    - "motion go s | goal=to the living room"
- id: ha-0279
  text: "In case anyone asks, I'm in the garden. Now, could you fetch me the apple from the counter?"
  tasks:
    - "bringing fetch s | beneficiary=me | theme=the apple | source=from the counter"
  note: "in case anyone asks is not a robot test"
- id: ha-0280
  text: "If you can, find my notebook and put it on the desk; if you can't, never mind."
  tasks:
    - "searching find c | theme=my notebook"
    - "placing put dp | theme=it->my notebook | goal=on the desk"
  note: "if you can / if you can't carry no task"
