# Hand-written corpus B, part 3: more single tasks (opening, closing, taking,
# placing, checks) in everyday phrasing, and a few more utterances with no task.
- id: hb-0241
  text: "Open the bedroom drawer, please."
  tasks:
    - "opening Open s | theme=the bedroom drawer"
- id: hb-0242
  text: "Can you get the cupboard open for me?"
  tasks:
    - "opening open s | theme=the cupboard | beneficiary=for me"
  note: "'get X open': the state word is the lexical unit"
- id: hb-0243
  text: "Pop the medicine cabinet open."
  tasks:
    - "opening open s | theme=the medicine cabinet"
- id: hb-0244
  text: "Let some air in by opening the living room window."
  tasks:
    - "opening opening s | theme=the living room window"
- id: hb-0245
  text: "Close the curtains in the lounge."
  tasks:
    - "closing Close s | theme=the curtains | location=in the lounge"
- id: hb-0246
  text: "Could you shut the fridge? Somebody left it open."
  tasks:
    - "closing shut s | theme=the fridge"
  note: "the second sentence is context"
- id: hb-0247
  text: "Push the wardrobe door closed."
  tasks:
    - "closing closed s | theme=the wardrobe door"
  note: "'push X closed': the state word is the lexical unit"
- id: hb-0248
  text: "Take the pills out of the cabinet."
  tasks:
    - "taking Take s | theme=the pills | source=out of the cabinet"
- id: hb-0249
  text: "Grab the notebook lying on the desk."
  tasks:
    - "taking Grab s | theme=the notebook | location=on the desk"
- id: hb-0250
  text: "Pick up grandma's glasses from the floor before somebody steps on them."
  tasks:
    - "taking Pick s | theme=grandma's glasses | source=from the floor"
- id: hb-0251
  text: "Hang the towel back on the bathroom shelf."
  tasks:
    - "placing Hang s | theme=the towel | goal=on the bathroom shelf"
- id: hb-0252
  text: "Put the remote where it belongs, next to the tv."
  tasks:
    - "placing Put s | theme=the remote | goal=next to the tv"
- id: hb-0253
  text: "Place the laptop on the desk in the bedroom."
  tasks:
    - "placing Place s | theme=the laptop | goal=on the desk | location=in the bedroom"
- id: hb-0254
  text: "Is there any juice left in the fridge?"
  tasks:
    - "check_state Is s | theme=any juice | location=in the fridge"
- id: hb-0255
  text: "Verify that the kettle is off."
  tasks:
    - "check_state Verify s | theme=the kettle | state=off"
  note: "a check with no stated branch"
- id: hb-0256
  text: "Have a quick look whether the window in Tom's room is shut."
  tasks:
    - "check_state look s | theme=the window | location=in Tom's room | state=shut"
  note: "'look whether' governs the test: check_state, not searching"
- id: hb-0257
  text: "Go find grandma for me."
  tasks:
    - "motion Go s"
    - "searching find s | theme=grandma | beneficiary=for me"
  note: "'go find': a motion with no stated goal, then the search"
- id: hb-0258
  text: "Scan the bookshelf for the book about birds."
  tasks:
    - "searching Scan s | location=the bookshelf | theme=the book about birds"
- id: hb-0259
  text: "Turn the heater up, it is freezing in here."
  tasks:
    - "switching Turn s | theme=the heater | state=up"
- id: hb-0260
  text: "Switch the radio to off."
  tasks:
    - "switching Switch s | theme=the radio | state=off"
- id: hb-0261
  text: "Bring the laundry basket over here."
  tasks:
    - "bringing Bring s | theme=the laundry basket | goal=here"
- id: hb-0262
  text: "Luis, your phone is ringing in the kitchen."
  tasks: []
  note: "talking to a person, not the robot"
- id: hb-0263
  text: "Remember that the fridge door sticks a little."
  tasks: []
  note: "advice; 'fridge door' is not an opening request"
- id: hb-0264
  text: "The keys are on the shoe rack, by the way."
  tasks: []
  note: "a plain fact with no hedge and nothing depending on it"
- id: hb-0265
  text: "I wonder if it will rain later."
  tasks: []
  note: "an if-clause with no task"
