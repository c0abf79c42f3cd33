# Hand-written corpus B, complex part 3: more restated conditions, "once",
# "as soon as", "or else", "in case", "those", branches spread over sentences.
- id: hb-0211
  text: "If there is a pen on the desk, bring it to me; if there is not one, check the drawer."
  tasks:
    - "check_state is c | theme=a pen | location=on the desk"
    - "bringing bring dp | theme=it->a pen | beneficiary=to me"
    - "check_state is c | theme=one->a pen"
    - "searching check dn | location=the drawer"
  note: "'if there is not one' restates the condition and merges"
- id: hb-0212
  text: "Once the washing machine has finished, take the laundry out and hang it in the bathroom."
  tasks:
    - "check_state finished c | theme=the washing machine"
    - "taking take dp | theme=the laundry"
    - "placing hang dp | theme=it->the laundry | goal=in the bathroom"
  note: "once = when"
- id: hb-0213
  text: "As soon as you find my keys, put them on the shoe rack."
  tasks:
    - "searching find c | theme=my keys"
    - "placing put dp | theme=them->my keys | goal=on the shoe rack"
- id: hb-0214
  text: "Close the window, or else the cat will get out."
  tasks:
    - "closing Close s | theme=the window"
  note: "'or else' gives a reason here, not a branch"
- id: hb-0215
  text: "Take an extra blanket to the bedroom in case grandma gets cold tonight."
  tasks:
    - "bringing Take s | theme=an extra blanket | goal=to the bedroom"
  note: "a precaution the robot cannot test: the task is unconditional"
- id: hb-0216
  text: "Collect the dirty cups from the living room and put those in the sink."
  tasks:
    - "taking Collect s | theme=the dirty cups | source=from the living room"
    - "placing put s | theme=those->the dirty cups | goal=in the sink"
- id: hb-0217
  text: "Could you see if Tom is in the kitchen? If he is, give him the apple. If he is not, put it on the counter."
  tasks:
    - "check_state see c | theme=Tom | location=in the kitchen"
    - "check_state is@2 c | theme=he->Tom"
    - "bringing give dp | beneficiary=him->Tom | theme=the apple"
    - "check_state is c | theme=he@2->Tom"
    - "placing put dn | theme=it->the apple | goal=on the counter"
  note: "two restatements merge into the first check"
- id: hb-0218
  text: "Open the cupboard and get me a plate. If you can't, bring the bowl from the kitchen table instead."
  tasks:
    - "opening Open c | theme=the cupboard"
    - "bringing get dp | beneficiary=me | theme=a plate"
    - "bringing bring dn | theme=the bowl | source=from the kitchen table"
  note: "bare 'if you can't' carries no task; the first request is the condition"
- id: hb-0219
  text: "Take the juice out of the fridge and bring it to me. After that, close the fridge."
  tasks:
    - "taking Take s | theme=the juice | source=out of the fridge"
    - "bringing bring s | theme=it->the juice | beneficiary=to me"
    - "closing close s | theme=the fridge"
- id: hb-0220
  text: "The lamp in the bedroom is probably still on. Could you check, and turn it off if it is?"
  tasks:
    - "check_state is c | theme=The lamp | location=in the bedroom | state=on"
    - "check_state check c"
    - "switching turn dp | theme=it->The lamp | state=off"
    - "check_state is c | theme=it@2->The lamp"
  note: "hedge, then a bare 'check' and 'if it is': both restate and merge"
- id: hb-0221
  text: "Go to Luis's room and see whether his window is open. If it is open, shut it, because it's going to rain."
  tasks:
    - "motion Go s | goal=to Luis's room"
    - "check_state see c | theme=his window | state=open"
    - "check_state is@2 c | theme=it->his window | state=open@2"
    - "closing shut dp | theme=it@2->his window"
  note: "restated with the same state value: merges"
- id: hb-0222
  text: "I think the iron is still on in the bedroom. Please go there and switch it off if it is still on."
  tasks:
    - "check_state is c | theme=the iron | state=on | location=in the bedroom"
    - "motion go dp | goal=there->in the bedroom"
    - "switching switch dp | theme=it->the iron | state=off"
    - "check_state is c | theme=it@2->the iron | state=on@2"
  note: "hedge, then its restatement after two dependents; merged"
- id: hb-0223
  text: "Find the remote. If it is not in the living room, check the bedroom."
  tasks:
    - "searching Find s | theme=the remote"
    - "check_state is c | theme=it->the remote | location=in the living room"
    - "searching check dn | location=the bedroom"
- id: hb-0224
  text: "Bring Priya a glass of water. If the water bottle is empty, bring her some juice instead."
  tasks:
    - "bringing Bring dn | beneficiary=Priya | theme=a glass of water"
    - "check_state is c | theme=the water bottle | state=empty"
    - "bringing bring dp | beneficiary=her->Priya | theme=some juice"
  note: "'instead' turns the first request into the negative branch"
- id: hb-0225
  text: "Go to the kitchen, take the milk out of the fridge, put it on the counter, close the fridge and switch on the kettle."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "taking take s | theme=the milk | source=out of the fridge"
    - "placing put s | theme=it->the milk | goal=on the counter"
    - "closing close s | theme=the fridge"
    - "switching switch s | state=on | theme=the kettle"
- id: hb-0226
  text: "Is anyone in the bathroom? If not, turn off the light in there."
  tasks:
    - "check_state Is c | theme=anyone | location=in the bathroom"
    - "switching turn dn | state=off | theme=the light | location=in there"
- id: hb-0227
  text: "Take Anna the book. If she is sleeping, just leave it on her nightstand."
  tasks:
    - "bringing Take dn | beneficiary=Anna | theme=the book"
    - "check_state is c | theme=she->Anna | state=sleeping"
    - "placing leave dp | theme=it->the book | goal=on her nightstand"
  note: "'just' marks the alternative; the first request is the negative branch"
- id: hb-0228
  text: "Search the kitchen drawer for batteries. If you find some, put them in the remote; if not, tell me."
  tasks:
    - "searching Search c | location=the kitchen drawer | theme=batteries"
    - "searching find c | theme=some->batteries"
    - "placing put dp | theme=them->batteries | goal=in the remote"
  note: "restated with 'some'; bare 'if not' and telling carry no task"
- id: hb-0229
  text: "Could you switch on the radio in the kitchen, unless Tom is still asleep?"
  tasks:
    - "switching switch dn | state=on | theme=the radio | location=in the kitchen"
    - "check_state is c | theme=Tom | state=asleep"
- id: hb-0230
  text: "My glasses are probably on the desk. Bring them to me, please."
  tasks:
    - "check_state are c | theme=My glasses | location=on the desk"
    - "bringing Bring dp | theme=them->My glasses | beneficiary=to me"
- id: hb-0231
  text: "Open the front door for Tom and close it again once he is inside."
  tasks:
    - "opening Open s | theme=the front door | beneficiary=for Tom"
    - "closing close dp | theme=it->the front door"
    - "check_state is c | theme=he | location=inside"
  note: "'once' clause after its dependent; the opening comes first"
- id: hb-0232
  text: "When Anna gets home, switch on the hallway light and open the front door for her."
  tasks:
    - "check_state gets c | theme=Anna | location=home"
    - "switching switch dp | state=on | theme=the hallway light"
    - "opening open dp | theme=the front door | beneficiary=for her->Anna"
  note: "'when' clause as a condition"
- id: hb-0233
  text: "If Priya is still here, give her this notebook. If she is gone, put it on the bookshelf."
  tasks:
    - "check_state is c | theme=Priya | location=here"
    - "bringing give dp | beneficiary=her->Priya | theme=this notebook"
    - "check_state is c | theme=she->Priya | state=gone"
    - "placing put dn | theme=it->this notebook | goal=on the bookshelf"
  note: "the opposite restated ('gone' for 'here') merges; its task is dependent_negative"
- id: hb-0234
  text: "Grab my jacket from the wardrobe, pick up the keys from the shoe rack, then meet me at the front door."
  tasks:
    - "taking Grab s | theme=my jacket | source=from the wardrobe"
    - "taking pick s | theme=the keys | source=from the shoe rack"
    - "motion meet s | goal=at the front door"
- id: hb-0235
  text: "If the fan in the bedroom is running, turn it off. Otherwise turn it on."
  tasks:
    - "check_state is c | theme=the fan | location=in the bedroom | state=running"
    - "switching turn dp | theme=it->the fan | state=off"
    - "switching turn dn | theme=it@2->the fan | state=on"
- id: hb-0236
  text: "Can you check the fridge for milk? If you cannot find any, bring me the juice instead."
  tasks:
    - "searching check c | location=the fridge | theme=milk"
    - "searching find c | theme=any->milk"
    - "bringing bring dn | beneficiary=me | theme=the juice"
- id: hb-0237
  text: "Turn on the tv for grandma and, if the remote is not next to it, find it for her."
  tasks:
    - "switching Turn s | state=on | theme=the tv | beneficiary=for grandma"
    - "check_state is c | theme=the remote | location=next to it"
    - "searching find dn | theme=it@2->the remote | beneficiary=for her->for grandma"
- id: hb-0238
  text: "Bring me a bottle of water from the fridge. If the fridge is empty, bring me an apple instead."
  tasks:
    - "bringing Bring dn | beneficiary=me | theme=a bottle of water | source=from the fridge"
    - "check_state is c | theme=the fridge | state=empty"
    - "bringing bring dp | beneficiary=me | theme=an apple"
- id: hb-0239
  text: "Go to the living room and look for the remote on the sofa. If it is there, bring it to Tom. If it is not, look under the sofa."
  tasks:
    - "motion Go s | goal=to the living room"
    - "searching look c | theme=the remote | location=on the sofa"
    - "check_state is c | theme=it->the remote | location=there->on the sofa"
    - "bringing bring dp | theme=it@2->the remote | beneficiary=to Tom"
    - "check_state is c | theme=it@3->the remote"
    - "searching look dn | location=under the sofa"
- id: hb-0240
  text: "Put the pen away and close the drawer, unless Luis is still writing."
  tasks:
    - "placing Put dn | theme=the pen"
    - "closing close dn | theme=the drawer"
    - "check_state is c | theme=Luis | state=writing"
