# Hand-written corpus A, part 7: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0311
  text: "I reckon the pen is in the bedroom drawer. Open it and get the pen out for me, please."
  tasks:
    - "check_state is c | theme=the pen | location=in the bedroom drawer"
    - "opening Open dp | theme=it"
    - "bringing get dp | theme=the pen | beneficiary=for me"
  note: "I reckon hedge; it refers to the drawer inside a location"
- id: ha-0312
  text: "Leave the mug on the counter unless the counter is full, in that case put it on the kitchen table."
  tasks:
    - "placing Leave dn | theme=the mug | goal=on the counter"
    - "check_state is c | theme=the counter | state=full"
    - "placing put dp | theme=it->the mug | goal=on the kitchen table"
- id: ha-0313
  text: "Bring the laundry basket in from the balcony if it has started raining."
  tasks:
    - "bringing Bring dp | theme=the laundry basket | source=from the balcony"
    - "check_state started c | state=raining"
  note: "change-of-state predicate as the test"
- id: ha-0314
  text: "Could you go to the living room and find my phone? It may be on the sofa. If you cannot find it, look in the bedroom."
  tasks:
    - "motion go s | goal=to the living room"
    - "searching find c | theme=my phone"
    - "check_state be c | theme=It->my phone | location=on the sofa"
    - "searching find c | theme=it->my phone"
    - "searching look dn | location=in the bedroom"
  note: "hedge between the search and its failure clause"
- id: ha-0315
  text: "If the kitchen drawer is stuck, leave the keys on the table; otherwise put them in the drawer and close it."
  tasks:
    - "check_state is c | theme=the kitchen drawer | state=stuck"
    - "placing leave dp | theme=the keys | goal=on the table"
    - "placing put dn | theme=them->the keys | goal=in the drawer"
    - "closing close dn | theme=it"
- id: ha-0316
  text: "Turn on the lamp in the bedroom, and if it doesnt work, turn on the big light instead."
  tasks:
    - "switching Turn c | state=on | theme=the lamp | location=in the bedroom"
    - "switching turn dn | state=on | theme=the big light"
  note: "typo doesnt; the outcome of the first switching is the condition"
- id: ha-0317
  text: "Dad might still be asleep. If he is, don't open the blinds, just switch on the small lamp. Otherwise, open them."
  tasks:
    - "check_state be c | theme=Dad | state=asleep"
    - "check_state is c | theme=he->Dad"
    - "switching switch dp | state=on | theme=the small lamp"
    - "opening open dn | theme=them"
  note: "a negated request is not a task"
- id: ha-0318
  text: "Head into the bathroom, check whether the towel on the shelf is dry, and if it is, bring it to Priya; if it's wet, hang it on the door and bring her a fresh one from the wardrobe."
  tasks:
    - "motion Head s | goal=into the bathroom"
    - "check_state check c | theme=the towel on the shelf | state=dry"
    - "check_state is@2 c | theme=it->the towel on the shelf"
    - "bringing bring dp | theme=it->the towel on the shelf | beneficiary=to Priya"
    - "check_state 's c | theme=it->the towel on the shelf | state=wet"
    - "bringing bring dp | beneficiary=her | theme=a fresh one | source=from the wardrobe"
  note: "two tests with different states; hanging is not a task type"
- id: ha-0319
  text: "Is grandma's medicine on the bedside table? Then hand it to her. If not, fetch it from the cabinet in the bathroom."
  tasks:
    - "check_state Is c | theme=grandma's medicine | location=on the bedside table"
    - "bringing hand dp | theme=it->grandma's medicine | beneficiary=to her"
    - "bringing fetch dn | theme=it->grandma's medicine | source=from the cabinet in the bathroom"
  note: "question then an answer-branch with then"
- id: ha-0320
  text: "Walk to the kitchen, switch the radio on and put the kettle on for me, and after that come and sit in the lounge."
  tasks:
    - "motion Walk s | goal=to the kitchen"
    - "switching switch s | theme=the radio | state=on"
    - "switching put s | theme=the kettle | state=on | beneficiary=for me"
    - "motion come s"
  note: "put the kettle on is switching"
- id: ha-0321
  text: "If the living room is empty, turn off the tv and the lamp, and close the door behind you."
  tasks:
    - "check_state is c | theme=the living room | state=empty"
    - "switching turn dp | state=off | theme=the tv and the lamp"
    - "closing close dp | theme=the door"
- id: ha-0322
  text: "The kids have been playing in the hallway. Could you collect their toys, put them in the box and then vacuum?"
  tasks:
    - "taking collect s | theme=their toys"
    - "placing put s | theme=them->their toys | goal=in the box"
  note: "vacuuming is not a task type"
- id: ha-0323
  text: "Find out if the fridge is still open, close it if so, and then bring me a yogurt if there are any left."
  tasks:
    - "check_state Find c | theme=the fridge | state=open"
    - "closing close dp | theme=it->the fridge"
    - "bringing bring dp | beneficiary=me | theme=a yogurt"
    - "check_state are c | theme=any->a yogurt"
  note: "the second dependent comes before its own test"
- id: ha-0324
  text: "Search the bookshelf for the atlas, and if you can't find it there, try Tom's desk. Bring it to him when you find it."
  tasks:
    - "searching Search c | location=the bookshelf | theme=the atlas"
    - "searching find c | theme=it->the atlas | location=there->the bookshelf"
    - "searching try dn | location=Tom's desk"
    - "bringing Bring dp | theme=it->the atlas | beneficiary=to him"
    - "searching find c | theme=it->the atlas"
  note: "both restated finds merge; the bringing comes before its restated condition"
- id: ha-0325
  text: "Please take the towel from the bathroom shelf. Actually, take two towels, and put them on the bed in the bedroom."
  tasks:
    - "taking take@2 s | theme=two towels"
    - "placing put s | theme=them->two towels | goal=on the bed in the bedroom"
  note: "self-correction: only the corrected taking is a task"
- id: ha-0326
  text: "Luis left his wallet somewhere in the lounge. Look under the sofa cushions first; if it's not there, check the bookshelf, and bring it to him once you have it."
  tasks:
    - "searching Look s | location=under the sofa cushions"
    - "check_state 's c | theme=it | location=there->under the sofa cushions"
    - "searching check dn | location=the bookshelf"
    - "bringing bring s | theme=it | beneficiary=to him"
  note: "the first clause is context; the bringing follows both branches"
- id: ha-0327
  text: "Go to the kitchen and get the juice out of the fridge. If it's nearly empty, bring me the whole bottle, otherwise pour me a glass."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "taking get s | theme=the juice | source=out of the fridge"
    - "check_state 's c | theme=it->the juice | state=nearly empty"
    - "bringing bring dp | beneficiary=me | theme=the whole bottle"
  note: "pouring is not a task type"
- id: ha-0328
  text: "Hey, can you switch off the fan? And the lamp as well. Then shut the bedroom window please."
  tasks:
    - "switching switch s | state=off | theme=the fan"
    - "closing shut s | theme=the bedroom window"
  note: "the elided second switching has no verb"
- id: ha-0329
  text: "When the coffee is ready, bring a cup to dad and one to grandma."
  tasks:
    - "check_state is c | theme=the coffee | state=ready"
    - "bringing bring dp | theme=a cup | beneficiary=to dad"
  note: "the second bringing is elided"
- id: ha-0330
  text: "Check if the light in the hallway is on and the front door is closed. If the door is open, close it."
  tasks:
    - "check_state Check s | theme=the light in the hallway | state=on"
    - "check_state is@3 c | theme=the door | state=open"
    - "closing close dp | theme=it->the door"
  note: "the check has no dependents; the second test carries the branch"
- id: ha-0331
  text: "Could you please take the apple and the water bottle from the counter and give them to Anna? If she's not in the living room, leave them on the coffee table."
  tasks:
    - "taking take s | theme=the apple and the water bottle | source=from the counter"
    - "bringing give s | theme=them->the apple and the water bottle | beneficiary=to Anna"
    - "check_state 's c | theme=she | location=in the living room"
    - "placing leave dn | theme=them->the apple and the water bottle | goal=on the coffee table"
- id: ha-0332
  text: "Assuming the radio is off, turn it on and tune it to the news; if it's already on, just turn it up."
  tasks:
    - "check_state is c | theme=the radio | state=off"
    - "switching turn dp | theme=it->the radio | state=on"
    - "check_state 's c | theme=it->the radio | state=on@2"
    - "switching turn dp | theme=it->the radio | state=up"
  note: "tuning is not a task type"
- id: ha-0333
  text: "Bring the red mug from my desk to the kitchen. If there's still coffee in it, empty it first. Then put it in the dishwasher."
  tasks:
    - "bringing Bring s | theme=the red mug | source=from my desk | goal=to the kitchen"
    - "check_state 's c | theme=coffee | location=in it"
    - "placing put s | theme=it->the red mug | goal=in the dishwasher"
  note: "emptying is not a task type"
- id: ha-0334
  text: "Open the front door and check whether the parcel is outside. If it is, bring it in and put it on the shoe rack."
  tasks:
    - "opening Open s | theme=the front door"
    - "check_state check c | theme=the parcel | location=outside"
    - "check_state is@2 c | theme=it->the parcel"
    - "bringing bring dp | theme=it->the parcel | direction=in"
    - "placing put dp | theme=it->the parcel | goal=on the shoe rack"
- id: ha-0335
  text: "Could you move the laptop from the sofa to the desk, and if the charger is on the floor, put that on the desk too?"
  tasks:
    - "bringing move s | theme=the laptop | source=from the sofa | goal=to the desk"
    - "check_state is c | theme=the charger | location=on the floor"
    - "placing put dp | theme=that->the charger | goal=on the desk"
  note: "move an object is bringing"
