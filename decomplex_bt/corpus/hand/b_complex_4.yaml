# Hand-written corpus B, complex part 4: more co-reference (one, there, that),
# branches with several tasks on both sides, and long mixed chains.
- id: hb-0266
  text: "If there is a clean towel on the bathroom shelf, take one to Anna. If there is not, get one from the wardrobe and take that to her."
  tasks:
    - "check_state is c | theme=a clean towel | location=on the bathroom shelf"
    - "bringing take dp | theme=one->a clean towel | beneficiary=to Anna"
    - "check_state is c"
    - "taking get dn | theme=one@2->a clean towel | source=from the wardrobe"
    - "bringing take dn | theme=that->a clean towel | beneficiary=to her"
  note: "'if there is not' merges; the second 'one' is another towel"
- id: hb-0267
  text: "Go to the bedroom and look for my phone there. If you find it, put it on the charger; if you do not, check the sofa."
  tasks:
    - "motion Go s | goal=to the bedroom"
    - "searching look c | theme=my phone | location=there->to the bedroom"
    - "searching find c | theme=it->my phone"
    - "placing put dp | theme=it@2->my phone | goal=on the charger"
    - "searching check dn | location=the sofa"
- id: hb-0268
  text: "Can you check whether the fridge is closed properly? If it is not, close it and tell me whether the milk is still cold."
  tasks:
    - "check_state check c | theme=the fridge | state=closed"
    - "check_state is@2 c | theme=it->the fridge"
    - "closing close dn | theme=it@2->the fridge"
    - "check_state is dn | theme=the milk | state=cold"
  note: "a check as a dependent task in the negative branch"
- id: hb-0269
  text: "Bring me the notebook from my desk. If you see a pen there, bring that too."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the notebook | source=from my desk"
    - "check_state see c | theme=a pen | location=there->from my desk"
    - "bringing bring dp | theme=that->a pen"
- id: hb-0270
  text: "Switch off every light in the hallway, close the front door, turn the heating down, go to the bedroom and switch the lamp on."
  tasks:
    - "switching Switch s | state=off | theme=every light | location=in the hallway"
    - "closing close s | theme=the front door"
    - "switching turn s | theme=the heating | state=down"
    - "motion go s | goal=to the bedroom"
    - "switching switch s | theme=the lamp | state=on"
  note: "a bedtime routine of five tasks"
- id: hb-0271
  text: "If grandma is in the living room, turn on the tv and bring her the remote. If she is in the bedroom, bring her glasses there instead."
  tasks:
    - "check_state is c | theme=grandma | location=in the living room"
    - "switching turn dp | state=on | theme=the tv"
    - "bringing bring dp | beneficiary=her->grandma | theme=the remote"
    - "check_state is c | theme=she->grandma | location=in the bedroom"
    - "bringing bring dp | theme=her glasses | goal=there->in the bedroom"
  note: "two conditions with different locations: no merge"
- id: hb-0272
  text: "Tom, the robot will get it. Robot, please fetch the parcel from the front door."
  tasks:
    - "bringing fetch s | theme=the parcel | source=from the front door"
  note: "the first sentence is addressed to a person"
- id: hb-0273
  text: "Unless the kettle is already on, switch it on, then get two mugs out of the cupboard and put them on the counter."
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "switching switch dn | theme=it->the kettle | state=on@2"
    - "taking get s | theme=two mugs | source=out of the cupboard"
    - "placing put s | theme=them->two mugs | goal=on the counter"
  note: "unless first; 'then' ends the branch"
- id: hb-0274
  text: "Find Luis's headphones, they might be in the lounge, and leave them on his desk."
  tasks:
    - "searching Find dp | theme=Luis's headphones"
    - "check_state be c | theme=they->Luis's headphones | location=in the lounge"
    - "placing leave dp | theme=them->Luis's headphones | goal=on his desk"
  note: "a hedge between two requests: both depend on it"
- id: hb-0275
  text: "Is the laptop still on? If so, turn it off and put it back on the desk."
  tasks:
    - "check_state Is c | theme=the laptop | state=on"
    - "switching turn dp | theme=it->the laptop | state=off"
    - "placing put dp | theme=it@2->the laptop | goal=on the desk"
- id: hb-0276
  text: "The wardrobe might be open. Could you close it in case it is?"
  tasks:
    - "check_state be c | theme=The wardrobe | state=open"
    - "closing close dp | theme=it->The wardrobe"
    - "check_state is c | theme=it@2->The wardrobe"
  note: "hedge restated by 'in case it is' after the dependent; merged"
- id: hb-0277
  text: "Go to the kitchen. See if there are apples on the counter. If there are, put two in a bowl and bring the bowl to Priya in the lounge."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "check_state See c | theme=apples | location=on the counter"
    - "check_state are@2 c"
    - "placing put dp | theme=two->apples | goal=in a bowl"
    - "bringing bring dp | theme=the bowl | beneficiary=to Priya | location=in the lounge"
- id: hb-0278
  text: "When you are done in the kitchen, come to the bathroom and bring a towel with you."
  tasks:
    - "motion come s | goal=to the bathroom"
    - "bringing bring s | theme=a towel"
  note: "'when you are done' is timing, not a testable condition"
- id: hb-0279
  text: "My keys should be on the shoe rack. If they are, bring them to me. If they are not, look in the pocket of my coat."
  tasks:
    - "check_state be c | theme=My keys | location=on the shoe rack"
    - "check_state are c | theme=they->My keys"
    - "bringing bring dp | theme=them->My keys | beneficiary=to me"
    - "check_state are c | theme=they@2->My keys"
    - "searching look dn | location=in the pocket of my coat"
  note: "hedge restated positively and negatively in two sentences; both merge"
- id: hb-0280
  text: "Put the milk back in the fridge and close the door; if the fridge is full, leave the milk on the counter instead."
  tasks:
    - "placing Put dn | theme=the milk | goal=in the fridge"
    - "closing close dn | theme=the door"
    - "check_state is c | theme=the fridge | state=full"
    - "placing leave dp | theme=the milk | goal=on the counter"
  note: "'instead' makes the earlier requests the negative branch"
