# Hand-written corpus B, complex part 1: conditions after their dependents,
# conditions in another sentence, restated and merged conditions, unless,
# otherwise, "if not", "in case", "when you find it", co-reference.
- id: hb-0143
  text: "Bring me my glasses if they are on the nightstand."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=my glasses"
    - "check_state are c | theme=they->my glasses | location=on the nightstand"
  note: "dependent stated before its condition"
- id: hb-0144
  text: "I think my phone is on the sofa. Could you get it for me?"
  tasks:
    - "check_state is c | theme=my phone | location=on the sofa"
    - "bringing get dp | theme=it->my phone | beneficiary=for me"
  note: "hedged condition in the sentence before the request"
- id: hb-0145
  text: "If the front door is open, close it; if it is not, leave it alone."
  tasks:
    - "check_state is c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
    - "check_state is c | theme=it->the front door"
  note: "restated condition merges; 'leave it alone' is no task"
- id: hb-0146
  text: "Switch off the fan unless grandma is in the bedroom."
  tasks:
    - "switching Switch dn | state=off | theme=the fan"
    - "check_state is c | theme=grandma | location=in the bedroom"
  note: "unless"
- id: hb-0147
  text: "Bring me the milk if it is in the fridge, otherwise bring me some juice."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the milk"
    - "check_state is c | theme=it->the milk | location=in the fridge"
    - "bringing bring dn | beneficiary=me | theme=some juice"
  note: "otherwise"
- id: hb-0148
  text: "Look for my wallet in the bedroom, and when you find it, put it on the desk."
  tasks:
    - "searching Look c | theme=my wallet | location=in the bedroom"
    - "searching find c | theme=it->my wallet"
    - "placing put dp | theme=it->my wallet | goal=on the desk"
  note: "'when you find it' restates the search as a condition"
- id: hb-0149
  text: "In case the kettle is still on, switch it off."
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "switching switch dp | theme=it->the kettle | state=off"
  note: "in case = if"
- id: hb-0150
  text: "Check whether the stove is off; if not, turn it off."
  tasks:
    - "check_state Check c | theme=the stove | state=off"
    - "switching turn dn | theme=it->the stove | state=off@2"
  note: "bare 'if not' carries no task"
- id: hb-0151
  text: "If there is a clean mug in the cupboard, bring one to me."
  tasks:
    - "check_state is c | theme=a clean mug | location=in the cupboard"
    - "bringing bring dp | theme=one->a clean mug | beneficiary=to me"
  note: "existential condition; 'one' refers back"
- id: hb-0152
  text: "Go to the kitchen and look for the apple there."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "searching look s | theme=the apple | location=there->to the kitchen"
- id: hb-0153
  text: "Find my keys and give them to Tom."
  tasks:
    - "searching Find s | theme=my keys"
    - "bringing give s | theme=them->my keys | beneficiary=to Tom"
  note: "find-and-bring with no failure clause is sequential"
- id: hb-0154
  text: "Find my keys and give them to Tom. If you cannot find them, check the shoe rack."
  tasks:
    - "searching Find c | theme=my keys"
    - "bringing give dp | theme=them->my keys | beneficiary=to Tom"
    - "searching find c | theme=them->my keys"
    - "searching check dn | location=the shoe rack"
  note: "a later failure clause makes the find conditional; the restated find merges"
- id: hb-0155
  text: "Check if grandma is asleep. If she is, turn off the lamp, else bring her the book."
  tasks:
    - "check_state Check c | theme=grandma | state=asleep"
    - "check_state is@2 c | theme=she->grandma"
    - "switching turn dp | state=off | theme=the lamp"
    - "bringing bring dn | beneficiary=her->grandma | theme=the book"
  note: "restated 'if she is' merges into the check; else"
- id: hb-0156
  text: "The iron might still be on. If it is, switch it off."
  tasks:
    - "check_state be c | theme=The iron | state=on"
    - "check_state is c | theme=it->The iron"
    - "switching switch dp | theme=it->The iron | state=off"
  note: "hedged statement as condition, restated in the next sentence"
- id: hb-0157
  text: "Go to the kitchen, open the fridge, take out the juice, close the fridge again and bring the juice to Anna in the living room."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "opening open s | theme=the fridge"
    - "taking take s | theme=the juice"
    - "closing close s | theme=the fridge"
    - "bringing bring s | theme=the juice | beneficiary=to Anna | location=in the living room"
  note: "five-step chain"
- id: hb-0158
  text: "Try to open the window. If that does not work, turn on the fan instead."
  tasks:
    - "opening open c | theme=the window"
    - "switching turn dn | state=on | theme=the fan"
  note: "'if that does not work' carries no task"
- id: hb-0159
  text: "If you find a pen on the desk, bring it to Priya; if you cannot find one, search the bedroom drawer."
  tasks:
    - "searching find c | theme=a pen | location=on the desk"
    - "bringing bring dp | theme=it->a pen | beneficiary=to Priya"
    - "searching find c | theme=one->a pen"
    - "searching search dn | location=the bedroom drawer"
  note: "restated failure condition merges"
- id: hb-0160
  text: "Is the coffee still hot? Bring it to me if it is."
  tasks:
    - "check_state Is c | theme=the coffee | state=hot"
    - "bringing Bring dp | theme=it->the coffee | beneficiary=to me"
    - "check_state is c | theme=it@2->the coffee"
  note: "question as condition; restated after its dependent"
- id: hb-0161
  text: "Take the towel to the bathroom and hang it on the shelf, unless Anna is showering."
  tasks:
    - "bringing Take dn | theme=the towel | goal=to the bathroom"
    - "placing hang dn | theme=it->the towel | goal=on the shelf"
    - "check_state is c | theme=Anna | state=showering"
  note: "unless governs both tasks"
- id: hb-0162
  text: "If the lamp in the bedroom is on, turn it off, and then close the wardrobe."
  tasks:
    - "check_state is c | theme=the lamp | location=in the bedroom | state=on"
    - "switching turn dp | theme=it->the lamp | state=off"
    - "closing close s | theme=the wardrobe"
  note: "the last task is sequential, after the conditional"
- id: hb-0163
  text: "My laptop might be on the sofa. If it is, put it on my desk, please."
  tasks:
    - "check_state be c | theme=My laptop | location=on the sofa"
    - "check_state is c | theme=it->My laptop"
    - "placing put dp | theme=it->My laptop | goal=on my desk"
  note: "hedged statement restated in the next sentence"
- id: hb-0164
  text: "Please bring grandma her pills, they should be in the medicine cabinet."
  tasks:
    - "bringing bring dp | beneficiary=grandma | theme=her pills"
    - "check_state be c | theme=they->her pills | location=in the medicine cabinet"
  note: "hedged location after the request"
- id: hb-0165
  text: "Turn on the tv for Tom, and if the remote is not on the coffee table, look for it on the sofa."
  tasks:
    - "switching Turn s | state=on | theme=the tv | beneficiary=for Tom"
    - "check_state is c | theme=the remote | location=on the coffee table"
    - "searching look dn | theme=it->the remote | location=on the sofa"
- id: hb-0166
  text: "Open the fridge and check if there is any milk left. If there is, bring me a glass; if there is none, tell me."
  tasks:
    - "opening Open s | theme=the fridge"
    - "check_state check c | theme=any milk"
    - "check_state is@2 c"
    - "bringing bring dp | beneficiary=me | theme=a glass"
    - "check_state is c"
  note: "two restated conditions merge; telling is not a task type"
- id: hb-0167
  text: "Unless the front door is already closed, shut it, and then switch off the hallway light."
  tasks:
    - "check_state is c | theme=the front door | state=closed"
    - "closing shut dn | theme=it->the front door"
    - "switching switch s | state=off | theme=the hallway light"
  note: "unless first; 'and then' puts the light after the conditional"
- id: hb-0168
  text: "Grab my phone from the bedroom. I think it's on the bedside table."
  tasks:
    - "taking Grab dp | theme=my phone | source=from the bedroom"
    - "check_state 's c | theme=it->my phone | location=on the bedside table"
  note: "hedged location in the sentence after the request"
- id: hb-0169
  text: "Could you get the red mug from my desk? If it is not there, look in the kitchen."
  tasks:
    - "bringing get dp | theme=the red mug | source=from my desk"
    - "check_state is c | theme=it->the red mug | location=there->from my desk"
    - "searching look dn | location=in the kitchen"
  note: "the dependent's condition is in the following sentence"
- id: hb-0170
  text: "Switch on the radio if nobody is sleeping."
  tasks:
    - "switching Switch dp | state=on | theme=the radio"
    - "check_state is c | theme=nobody | state=sleeping"
- id: hb-0171
  text: "Look in the wardrobe for my blue scarf and bring it to me. If you cannot find it there, check the bedroom drawer."
  tasks:
    - "searching Look c | location=in the wardrobe | theme=my blue scarf"
    - "bringing bring dp | theme=it->my blue scarf | beneficiary=to me"
    - "searching find c | theme=it@2->my blue scarf | location=there->in the wardrobe"
    - "searching check dn | location=the bedroom drawer"
  note: "restated failure clause with 'there' merges into the search"
- id: hb-0172
  text: "Go to the living room, switch the tv off, pick up the remote, put it on the bookshelf, and come back here."
  tasks:
    - "motion Go s | goal=to the living room"
    - "switching switch s | theme=the tv | state=off"
    - "taking pick s | theme=the remote"
    - "placing put s | theme=it->the remote | goal=on the bookshelf"
    - "motion come s | goal=here"
  note: "five-step chain with co-reference"
- id: hb-0173
  text: "If Anna is in the kitchen, give her the apple. Otherwise leave it on the counter."
  tasks:
    - "check_state is c | theme=Anna | location=in the kitchen"
    - "bringing give dp | beneficiary=her->Anna | theme=the apple"
    - "placing leave dn | theme=it->the apple | goal=on the counter"
  note: "otherwise in the next sentence"
- id: hb-0174
  text: "When the kettle has boiled, turn it off and bring Tom a cup of tea."
  tasks:
    - "check_state boiled c | theme=the kettle"
    - "switching turn dp | theme=it->the kettle | state=off"
    - "bringing bring dp | beneficiary=Tom | theme=a cup of tea"
  note: "'when' clause as a condition; predicate verb as LU"
- id: hb-0175
  text: "Put the keys on the shoe rack if they are still in your gripper."
  tasks:
    - "placing Put dp | theme=the keys | goal=on the shoe rack"
    - "check_state are c | theme=they->the keys | location=in your gripper"
- id: hb-0176
  text: "Close the bathroom cabinet if it is open. Switch the light off if it is on."
  tasks:
    - "closing Close dp | theme=the bathroom cabinet"
    - "check_state is c | theme=it->the bathroom cabinet | state=open"
    - "switching Switch dp | theme=the light | state=off"
    - "check_state is c | theme=it@2->the light | state=on"
  note: "two conditions, each after its dependent in its own sentence"
- id: hb-0177
  text: "Search the living room for my glasses. If you find them, bring them to me. If you do not, search the bedroom."
  tasks:
    - "searching Search c | location=the living room | theme=my glasses"
    - "searching find c | theme=them->my glasses"
    - "bringing bring dp | theme=them@2->my glasses | beneficiary=to me"
    - "searching search dn | location=the bedroom"
  note: "'if you do not' carries no task"
- id: hb-0178
  text: "The towel in the bathroom is probably wet. If it is, take it to the laundry basket and put a dry one on the shelf."
  tasks:
    - "check_state is c | theme=The towel | location=in the bathroom | state=wet"
    - "check_state is c | theme=it->The towel"
    - "bringing take dp | theme=it@2->The towel | goal=to the laundry basket"
    - "placing put dp | theme=a dry one | goal=on the shelf"
  note: "'a dry one' is a new towel, not co-reference"
- id: hb-0179
  text: "Can you check if my phone is charging? If it is not, plug it in and leave it on the desk."
  tasks:
    - "check_state check c | theme=my phone | state=charging"
    - "check_state is@2 c | theme=it->my phone"
    - "placing leave dn | theme=it@3->my phone | goal=on the desk"
  note: "plugging in is not a task type"
- id: hb-0180
  text: "If the remote is not on the coffee table, look for it on the sofa. Bring it here either way."
  tasks:
    - "check_state is c | theme=the remote | location=on the coffee table"
    - "searching look dn | theme=it->the remote | location=on the sofa"
    - "bringing Bring s | theme=it@2->the remote | goal=here"
  note: "'either way' makes the last task sequential"
