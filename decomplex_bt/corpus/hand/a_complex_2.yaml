# Hand-written corpus A, part 2: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0041
  text: "Can you please grab the apple from the counter and leave it on the coffee table for Luis"
  tasks:
    - "taking grab s | theme=the apple | source=from the counter"
    - "placing leave s | theme=it->the apple | goal=on the coffee table | beneficiary=for Luis"
- id: ha-0042
  text: "Go into the bedroom, find the laptop and deliver it to Priya, she is working in the kitchen."
  tasks:
    - "motion Go s | goal=into the bedroom"
    - "searching find s | theme=the laptop"
    - "bringing deliver s | theme=it->the laptop | beneficiary=to Priya"
  note: "find and bring with no failure clause: all sequential"
- id: ha-0043
  text: "Find the laptop and bring it to me, if you can't find it just check the desk in the bedroom."
  tasks:
    - "searching Find c | theme=the laptop"
    - "bringing bring dp | theme=it->the laptop | beneficiary=to me"
    - "searching find c | theme=it->the laptop"
    - "searching check dn | location=the desk in the bedroom"
  note: "later failure clause makes the find conditional"
- id: ha-0044
  text: "if mom is in the kitchen tell her dinner is ready, otherwise go to the bedroom and switch off the lamp"
  tasks:
    - "check_state is c | theme=mom | location=in the kitchen"
    - "motion go dn | goal=to the bedroom"
    - "switching switch dn | state=off | theme=the lamp"
  note: "telling is not a task type; only the else branch has tasks"
- id: ha-0045
  text: "Would you mind shutting the wardrobe? And close the bedroom drawer too, then turn off the fan."
  tasks:
    - "closing shutting s | theme=the wardrobe"
    - "closing close s | theme=the bedroom drawer"
    - "switching turn s | state=off | theme=the fan"
- id: ha-0046
  text: "The remote should be on the coffee table. If it is, bring it to me, if it is not, check the sofa."
  tasks:
    - "check_state be c | theme=The remote | location=on the coffee table"
    - "check_state is c | theme=it->The remote"
    - "bringing bring dp | theme=it->The remote | beneficiary=to me"
    - "check_state is c | theme=it->The remote"
    - "searching check dn | location=the sofa"
  note: "hedge, then both restated branches merge"
- id: ha-0047
  text: "Switch on the kettle, and once it has boiled pour a cup and bring it to grandma."
  tasks:
    - "switching Switch s | state=on | theme=the kettle"
    - "bringing bring s | theme=it | beneficiary=to grandma"
  note: "boiling and pouring are not task types"
- id: ha-0048
  text: "when you find the keys put them in the bowl by the door"
  tasks:
    - "searching find c | theme=the keys"
    - "placing put dp | theme=them->the keys | goal=in the bowl by the door"
  note: "when as condition"
- id: ha-0049
  text: "Please open the fridge, take out the juice and the milk, close it again and put both on the kitchen table."
  tasks:
    - "opening open s | theme=the fridge"
    - "taking take s | theme=the juice and the milk"
    - "closing close s | theme=it->the fridge"
    - "placing put s | theme=both->the juice and the milk | goal=on the kitchen table"
- id: ha-0050
  text: "I'm not sure where my phone is. Could you look on the sofa, and if you find it bring it to me."
  tasks:
    - "searching look c | location=on the sofa"
    - "searching find c | theme=it"
    - "bringing bring dp | theme=it@2 | beneficiary=to me"
  note: "the phone is named only in a context clause"
- id: ha-0051
  text: "Could you check if the front door is open and if it is, close it? Then switch off the hallway light."
  tasks:
    - "check_state check c | theme=the front door | state=open"
    - "check_state is@2 c | theme=it->the front door"
    - "closing close dp | theme=it->the front door"
    - "switching switch s | state=off | theme=the hallway light"
- id: ha-0052
  text: "Take the towel to the bathroom and hang it up, then come back to the living room."
  tasks:
    - "bringing Take s | theme=the towel | goal=to the bathroom"
    - "motion come s | goal=to the living room"
  note: "take to a place = bringing; hanging is not a task type"
- id: ha-0053
  text: "Hey robot, anna is cold. Please close the window in the bedroom and turn off the fan, and bring her a blanket from the wardrobe."
  tasks:
    - "closing close s | theme=the window | location=in the bedroom"
    - "switching turn s | state=off | theme=the fan"
    - "bringing bring s | beneficiary=her | theme=a blanket | source=from the wardrobe"
  note: "context sentence then three sequential tasks"
- id: ha-0054
  text: "Look in the kitchen drawer for the scissors and if they're there, give them to Tom, if not try the desk."
  tasks:
    - "searching Look s | location=in the kitchen drawer | theme=the scissors"
    - "check_state 're c | theme=they->the scissors | location=there->in the kitchen drawer"
    - "bringing give dp | theme=them->the scissors | beneficiary=to Tom"
    - "searching try dn | location=the desk"
  note: "try as searching in the else branch"
- id: ha-0055
  text: "is the milk still in the fridge? bring it over if it is, and if it's not there, get me the juice."
  tasks:
    - "check_state is c | theme=the milk | location=in the fridge"
    - "bringing bring dp | theme=it->the milk"
    - "check_state is c | theme=it->the milk"
    - "check_state 's c | theme=it->the milk | location=there->in the fridge"
    - "bringing get dn | beneficiary=me | theme=the juice"
  note: "question as condition, both branches restated"
- id: ha-0056
  text: "First collect the dirty cups from the living room, put them in the dishwasher and turn the dishwasher on. After that, open the blinds."
  tasks:
    - "taking collect s | theme=the dirty cups | source=from the living room"
    - "placing put s | theme=them->the dirty cups | goal=in the dishwasher"
    - "switching turn s | theme=the dishwasher | state=on"
    - "opening open s | theme=the blinds"
  note: "first ... after that; dishwasher and blinds outside the apartment"
- id: ha-0057
  text: "Drop the keys on the shoe rack before you go to the kitchen, and when you are there switch on the radio."
  tasks:
    - "placing Drop s | theme=the keys | goal=on the shoe rack"
    - "motion go s | goal=to the kitchen"
    - "switching switch s | state=on | theme=the radio"
  note: "before you, keeping textual order; when you are there is not a test"
- id: ha-0058
  text: "I'd like a coffee. If it's still hot, bring it to me; if it has gone cold, just switch the kettle on."
  tasks:
    - "check_state 's c | theme=it | state=hot"
    - "bringing bring dp | theme=it | beneficiary=to me"
    - "check_state gone c | theme=it | state=cold"
    - "switching switch dp | theme=the kettle | state=on"
  note: "two different tests, each with a positive dependent"
- id: ha-0059
  text: "Can you go and see whether the bathroom light is on, and turn it off if it is? Then close the cabinet."
  tasks:
    - "motion go s"
    - "check_state see c | theme=the bathroom light | state=on"
    - "switching turn dp | theme=it->the bathroom light | state=off"
    - "check_state is c | theme=it->the bathroom light"
    - "closing close s | theme=the cabinet"
- id: ha-0060
  text: "Tom wants his notebook, it might be on the desk or on the bookshelf. Could you find it and hand it to him?"
  tasks:
    - "check_state be c | theme=it | location=on the desk or on the bookshelf"
    - "searching find dp | theme=it"
    - "bringing hand dp | theme=it | beneficiary=to him"
  note: "hedge with two locations"
- id: ha-0061
  text: "Could you fetch my spectacles from the bedside table, and if they're not there check the bathroom shelf"
  tasks:
    - "bringing fetch s | theme=my spectacles | source=from the bedside table"
    - "check_state 're c | theme=they->my spectacles | location=there->from the bedside table"
    - "searching check dn | location=the bathroom shelf"
  note: "failure clause restates where the object should be"
- id: ha-0062
  text: "Walk to the kitchen, open the cupboard and get two mugs out, then put them on the counter next to the kettle and switch the kettle on."
  tasks:
    - "motion Walk s | goal=to the kitchen"
    - "opening open s | theme=the cupboard"
    - "taking get s | theme=two mugs"
    - "placing put s | theme=them->two mugs | goal=on the counter next to the kettle"
    - "switching switch s | theme=the kettle | state=on"
  note: "five sequential tasks"
- id: ha-0063
  text: "unless the kids are asleep, switch the tv on for them"
  tasks:
    - "check_state are c | theme=the kids | state=asleep"
    - "switching switch dn | theme=the tv | state=on | beneficiary=for them->the kids"
  note: "unless before the dependent"
- id: ha-0064
  text: "If you can find the remote, turn the tv off. If you can't, never mind."
  tasks:
    - "searching find c | theme=the remote"
    - "switching turn dp | theme=the tv | state=off"
  note: "negative branch names no task the robot can do"
- id: ha-0065
  text: "The kitchen light is probably still on, can you go and switch it off and also close the fridge door if it is open"
  tasks:
    - "check_state is c | theme=The kitchen light | state=on"
    - "motion go dp"
    - "switching switch dp | theme=it->The kitchen light | state=off"
    - "closing close dp | theme=the fridge door"
    - "check_state is c | theme=it->the fridge door | state=open"
  note: "hedge; the closing depends on the later condition"
- id: ha-0066
  text: "Grab the laptop off the desk, carry it to the living room and set it down on the sofa."
  tasks:
    - "taking Grab s | theme=the laptop | source=off the desk"
    - "bringing carry s | theme=it->the laptop | goal=to the living room"
    - "placing set s | theme=it->the laptop | goal=on the sofa"
- id: ha-0067
  text: "Please locate my wallet, I think it's in my jacket in the hallway. If it's not there look on the shoe rack."
  tasks:
    - "searching locate s | theme=my wallet"
    - "check_state 's c | theme=it->my wallet | location=in my jacket in the hallway"
    - "check_state 's c | theme=it->my wallet | location=there->in my jacket in the hallway"
    - "searching look dn | location=on the shoe rack"
  note: "hedge after the request, restated negative condition"
- id: ha-0068
  text: "Provided the bathroom door is shut, open it, grab the towel from the shelf and bring it to Priya."
  tasks:
    - "check_state is c | theme=the bathroom door | state=shut"
    - "opening open dp | theme=it->the bathroom door"
    - "taking grab dp | theme=the towel | source=from the shelf"
    - "bringing bring dp | theme=it->the towel | beneficiary=to Priya"
  note: "provided, three dependents"
- id: ha-0069
  text: "Is there an apple on the counter? If yes, bring it to me. If not, get me a banana from the fridge instead."
  tasks:
    - "check_state Is c | theme=an apple | location=on the counter"
    - "bringing bring dp | theme=it->an apple | beneficiary=to me"
    - "bringing get dn | beneficiary=me | theme=a banana | source=from the fridge"
  note: "question as condition, if yes / if not"
- id: ha-0070
  text: "go to the bedroom and check the wardrobe for my grey sweater, if you find it put it on the bed"
  tasks:
    - "motion go s | goal=to the bedroom"
    - "searching check c | location=the wardrobe | theme=my grey sweater"
    - "searching find c | theme=it->my grey sweater"
    - "placing put dp | theme=it@2->my grey sweater | goal=on the bed"
- id: ha-0071
  text: "When the kettle is on, stop it, I do not want it to boil dry. Then go and close the window in the kitchen."
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "switching stop dp | theme=it->the kettle"
    - "motion go s"
    - "closing close s | theme=the window | location=in the kitchen"
- id: ha-0072
  text: "Hand me my phone, it should be charging on the desk, and then turn off the lamp please."
  tasks:
    - "bringing Hand dp | beneficiary=me | theme=my phone"
    - "check_state be c | theme=it->my phone | location=on the desk"
    - "switching turn s | state=off | theme=the lamp"
  note: "hedge after the dependent"
- id: ha-0073
  text: "Can you see if grandma's medicine is in the cabinet? If it is, take it to her. If it's not, look in the kitchen drawer and tell me."
  tasks:
    - "check_state see c | theme=grandma's medicine | location=in the cabinet"
    - "check_state is@2 c | theme=it->grandma's medicine"
    - "bringing take dp | theme=it->grandma's medicine | beneficiary=to her"
    - "check_state 's c | theme=it->grandma's medicine"
    - "searching look dn | location=in the kitchen drawer"
- id: ha-0074
  text: "I need you to put the milk back in the fridge, then close the fridge and wipe the table. After that come to the lounge."
  tasks:
    - "placing put s | theme=the milk | goal=in the fridge"
    - "closing close s | theme=the fridge"
    - "motion come s | goal=to the lounge"
  note: "wiping is not a task type"
- id: ha-0075
  text: "if dad is asleep leave the book on the bedside table, otherwise hand it to him"
  tasks:
    - "check_state is c | theme=dad | state=asleep"
    - "placing leave dp | theme=the book | goal=on the bedside table"
    - "bringing hand dn | theme=it->the book | beneficiary=to him"
- id: ha-0076
  text: "Search the garage for the toolbox; if you can't find it there, check the balcony. When you find it, bring it to Luis."
  tasks:
    - "searching Search c | location=the garage | theme=the toolbox"
    - "searching find c | theme=it->the toolbox | location=there->the garage"
    - "searching check dn | location=the balcony"
    - "searching find c | theme=it->the toolbox"
    - "bringing bring dp | theme=it->the toolbox | beneficiary=to Luis"
- id: ha-0077
  text: "Please power off the laptop and shut the bedroom drawer, then head back to the hallway"
  tasks:
    - "switching power s | state=off | theme=the laptop"
    - "closing shut s | theme=the bedroom drawer"
    - "motion head s | goal=to the hallway"
- id: ha-0078
  text: "If the tv is on, turn it off, otherwise do not bother."
  tasks:
    - "check_state is c | theme=the tv | state=on"
    - "switching turn dp | theme=it->the tv | state=off"
- id: ha-0079
  text: "There should be a bottle of water on the counter. Get it for Tom, and if it's empty fill it up first."
  tasks:
    - "check_state be c | theme=a bottle of water | location=on the counter"
    - "bringing Get dp | theme=it->a bottle of water | beneficiary=for Tom"
    - "check_state 's c | theme=it->a bottle of water | state=empty"
  note: "existential hedge; the emptiness test has no robot dependents (filling is not a task type)"
- id: ha-0080
  text: "take the red mug off the desk and drop it in the dishwasher, then start the dishwasher"
  tasks:
    - "taking take s | theme=the red mug | source=off the desk"
    - "placing drop s | theme=it->the red mug | goal=in the dishwasher"
    - "switching start s | theme=the dishwasher"
