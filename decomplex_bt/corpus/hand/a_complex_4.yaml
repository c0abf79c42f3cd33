# Hand-written corpus A, part 4: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0121
  text: "I'm pretty sure I left the fridge open. Close it for me, would you, and put the juice back inside if it's on the counter."
  tasks:
    - "closing Close s | theme=it | beneficiary=for me"
    - "placing put dp | theme=the juice | goal=inside"
    - "check_state 's c | theme=it->the juice | location=on the counter"
  note: "I left the fridge open is context, not a copula hedge"
- id: ha-0122
  text: "can u get my phone charger from the bedroom and bring it to the kitchen, thx"
  tasks:
    - "taking get s | theme=my phone charger | source=from the bedroom"
    - "bringing bring s | theme=it->my phone charger | goal=to the kitchen"
  note: "texting style"
- id: ha-0123
  text: "If the lamp is off, switch it on. If it is on already, switch off the fan instead."
  tasks:
    - "check_state is c | theme=the lamp | state=off"
    - "switching switch dp | theme=it->the lamp | state=on"
    - "check_state is c | theme=it->the lamp | state=on"
    - "switching switch dp | state=off | theme=the fan"
  note: "the second test has the opposite state: its own conditional"
- id: ha-0124
  text: "Could you check the sofa for my glasses, and if they are not there, try the nightstand. Bring them to me once you find them."
  tasks:
    - "searching check c | location=the sofa | theme=my glasses"
    - "check_state are c | theme=they->my glasses | location=there->the sofa"
    - "searching try dn | location=the nightstand"
    - "bringing Bring dp | theme=them->my glasses | beneficiary=to me"
    - "searching find c | theme=them->my glasses"
  note: "restated location test with a negative branch; the find merges into the check"
- id: ha-0125
  text: "Put the red mug on the desk, then take the other mug to the kitchen and leave it in the sink."
  tasks:
    - "placing Put s | theme=the red mug | goal=on the desk"
    - "bringing take s | theme=the other mug | goal=to the kitchen"
    - "placing leave s | theme=it->the other mug | goal=in the sink"
- id: ha-0126
  text: "Dad thinks he left his glasses in the bathroom. Can you look there, and if you find them give them to him, he's in the lounge."
  tasks:
    - "searching look c | location=there"
    - "searching find c | theme=them"
    - "bringing give dp | theme=them@2 | beneficiary=to him"
- id: ha-0127
  text: "Shut the wardrobe door and switch off the light, then go to the hallway and check that the front door is closed."
  tasks:
    - "closing Shut s | theme=the wardrobe door"
    - "switching switch s | state=off | theme=the light"
    - "motion go s | goal=to the hallway"
    - "check_state check s | theme=the front door | state=closed"
- id: ha-0128
  text: "The milk should be in the fridge, but if it's not, look on the counter. Either way, bring me a glass of it."
  tasks:
    - "check_state be c | theme=The milk | location=in the fridge"
    - "check_state 's c | theme=it->The milk"
    - "searching look dn | location=on the counter"
    - "bringing bring s | beneficiary=me | theme=a glass of it"
  note: "either way starts a sequential task"
- id: ha-0129
  text: "If you come across Priya's scarf, hang on to it and give it to her tonight."
  tasks:
    - "searching come c | theme=Priya's scarf"
    - "bringing give dp | theme=it->Priya's scarf | beneficiary=to her"
  note: "come across = find; hang on to is not a task"
- id: ha-0130
  text: "Please open the medicine cabinet, and if there are any pills left, bring them to grandma. Close the cabinet afterwards."
  tasks:
    - "opening open s | theme=the medicine cabinet"
    - "check_state are c | theme=any pills"
    - "bringing bring dp | theme=them->any pills | beneficiary=to grandma"
    - "closing Close s | theme=the cabinet"
- id: ha-0131
  text: "Go to the bedroom. Is the window open? If it is, close it. If it's not, open it a little. Then come back to me."
  tasks:
    - "motion Go s | goal=to the bedroom"
    - "check_state Is c | theme=the window | state=open"
    - "check_state is c | theme=it->the window"
    - "closing close dp | theme=it->the window"
    - "check_state 's c | theme=it->the window"
    - "opening open dn | theme=it->the window"
    - "motion come s | goal=to me"
  note: "seven tasks: question, both restated branches, then a sequence"
- id: ha-0132
  text: "when you find the kitchen scissors, place them in the drawer and close it"
  tasks:
    - "searching find c | theme=the kitchen scissors"
    - "placing place dp | theme=them->the kitchen scissors | goal=in the drawer"
    - "closing close dp | theme=it"
- id: ha-0133
  text: "I need the remote, the tv is on and it's too loud. It's usually on the coffee table. Bring it to me and turn the tv off."
  tasks:
    - "check_state 's@2 c | theme=It | location=on the coffee table"
    - "bringing Bring dp | theme=it | beneficiary=to me"
    - "switching turn s | theme=the tv | state=off"
  note: "usually hedges where the remote is; context clauses carry no task"
- id: ha-0134
  text: "Stick the notebook in my bag, it's on the chair in the hallway, and put the pen in there too."
  tasks:
    - "placing Stick s | theme=the notebook | goal=in my bag"
    - "placing put s | theme=the pen | goal=in there"
- id: ha-0135
  text: "Unless the light in the hallway is already on, switch it on, and open the front door for Luis."
  tasks:
    - "check_state is c | theme=the light in the hallway | state=on"
    - "switching switch dn | theme=it->the light in the hallway | state=on@2"
    - "opening open s | theme=the front door | beneficiary=for Luis"
  note: "unless before the dependent, then an independent task"
- id: ha-0136
  text: "Bring the apple and the water bottle from the counter to the living room, and if the kids are there, give the apple to Tom."
  tasks:
    - "bringing Bring s | theme=the apple and the water bottle | source=from the counter | goal=to the living room"
    - "check_state are c | theme=the kids | location=there->to the living room"
    - "bringing give dp | theme=the apple | beneficiary=to Tom"
- id: ha-0137
  text: "Can you go to the kitchen and find out if the kettle is still on? If yes, switch it off, if no, just come back here."
  tasks:
    - "motion go s | goal=to the kitchen"
    - "check_state find c | theme=the kettle | state=on"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "motion come dn | goal=here"
  note: "find out if is a state test"
- id: ha-0138
  text: "Take the laundry basket from the bathroom to the balcony, and if it's sunny, open the balcony door."
  tasks:
    - "bringing Take s | theme=the laundry basket | source=from the bathroom | goal=to the balcony"
    - "check_state 's c | state=sunny"
    - "opening open dp | theme=the balcony door"
- id: ha-0139
  text: "Fetch my laptop for me, it should be on the desk. If it is not there, look on the bed."
  tasks:
    - "bringing Fetch dp | theme=my laptop | beneficiary=for me"
    - "check_state be c | theme=it->my laptop | location=on the desk"
    - "check_state is c | theme=it->my laptop | location=there->on the desk"
    - "searching look dn | location=on the bed"
- id: ha-0140
  text: "Head to the kitchen and put away the groceries. The milk and the juice go in the fridge, the apples on the counter."
  tasks:
    - "motion Head s | goal=to the kitchen"
    - "placing put s | theme=the groceries"
  note: "the second sentence describes where things go without task verbs"
- id: ha-0141
  text: "Assuming the bedroom drawer is unlocked, open it, take out my passport and place it on the desk."
  tasks:
    - "check_state is c | theme=the bedroom drawer | state=unlocked"
    - "opening open dp | theme=it->the bedroom drawer"
    - "taking take dp | theme=my passport"
    - "placing place dp | theme=it->my passport | goal=on the desk"
- id: ha-0142
  text: "bring me the milk when you find it, and if you cant find it bring the juice"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=the milk"
    - "searching find c | theme=it->the milk"
    - "searching find c | theme=it->the milk"
    - "bringing bring dn | theme=the juice"
  note: "dependent before its condition; typo cant"
- id: ha-0143
  text: "Turn off the tv with the remote, and if that does not work, go to the living room and switch it off at the wall."
  tasks:
    - "switching Turn c | state=off | theme=the tv | manner=with the remote"
    - "motion go dn | goal=to the living room"
    - "switching switch dn | theme=it->the tv | state=off"
  note: "the outcome of an action is the condition; if that does not work"
- id: ha-0144
  text: "Locate the notebook Tom was writing in this morning, it might be in the living room, and hand it to him."
  tasks:
    - "searching Locate s | theme=the notebook Tom was writing in this morning"
    - "check_state be c | theme=it->the notebook Tom was writing in this morning | location=in the living room"
    - "bringing hand dp | theme=it->the notebook Tom was writing in this morning | beneficiary=to him"
- id: ha-0145
  text: "Could you walk to the front door and check if it's locked. If it is not, give me a shout. Then turn off the hallway light."
  tasks:
    - "motion walk s | goal=to the front door"
    - "check_state check c | theme=it | state=locked"
    - "check_state is c | theme=it"
    - "switching turn s | state=off | theme=the hallway light"
  note: "giving a shout is not a task; the test has no robot dependents"
- id: ha-0146
  text: "Please release the cup gently on the counter and then go back to the living room."
  tasks:
    - "placing release s | theme=the cup | goal=on the counter"
    - "motion go s | goal=to the living room"
- id: ha-0147
  text: "If the fan is still running in the bedroom, stop it. Otherwise, switch on the radio for the kids. After that close the bedroom door."
  tasks:
    - "check_state is c | theme=the fan | state=running | location=in the bedroom"
    - "switching stop dp | theme=it->the fan"
    - "switching switch dn | state=on | theme=the radio | beneficiary=for the kids"
    - "closing close s | theme=the bedroom door"
- id: ha-0148
  text: "Would you collect the books from the sofa and the coffee table and put them back on the bookshelf"
  tasks:
    - "taking collect s | theme=the books | source=from the sofa and the coffee table"
    - "placing put s | theme=them->the books | goal=on the bookshelf"
- id: ha-0149
  text: "The kettle might be empty. If it is, tell me; if it is not, just switch it on."
  tasks:
    - "check_state be c | theme=The kettle | state=empty"
    - "check_state is c | theme=it->The kettle"
    - "check_state is c | theme=it->The kettle"
    - "switching switch dn | theme=it->The kettle | state=on"
  note: "hedge with both branches restated; telling is not a task"
- id: ha-0150
  text: "Go to the bathroom and look in the cabinet for the pills. In case you don't find them there, check the kitchen drawer. Bring them to grandma."
  tasks:
    - "motion Go s | goal=to the bathroom"
    - "searching look c | location=in the cabinet | theme=the pills"
    - "searching find c | theme=them->the pills | location=there->in the cabinet"
    - "searching check dn | location=the kitchen drawer"
    - "bringing Bring s | theme=them->the pills | beneficiary=to grandma"
  note: "in case you don't find them: restated negative condition"
- id: ha-0151
  text: "hey can you check if the garage door is open and close it if it is, then drive back to the hallway"
  tasks:
    - "check_state check c | theme=the garage door | state=open"
    - "closing close dp | theme=it->the garage door"
    - "check_state is c | theme=it->the garage door"
    - "motion drive s | goal=to the hallway"
- id: ha-0152
  text: "Mom asked for her phone. I think it's in the kitchen, on the table. Give it to her please, and if it's not there check the counter."
  tasks:
    - "check_state 's c | theme=it | location=on the table"
    - "bringing Give dp | theme=it | beneficiary=to her"
    - "check_state 's c | theme=it | location=there->on the table"
    - "searching check dn | location=the counter"
- id: ha-0153
  text: "Open the wardrobe, get my jacket and bring it to me in the hallway. Don't forget to close the wardrobe."
  tasks:
    - "opening Open s | theme=the wardrobe"
    - "taking get s | theme=my jacket"
    - "bringing bring s | theme=it->my jacket | beneficiary=to me | goal=in the hallway"
    - "closing close s | theme=the wardrobe"
- id: ha-0154
  text: "Could you find out whether there's any coffee left? If there is, heat it up and bring it to Anna, otherwise bring her a juice."
  tasks:
    - "check_state find c | theme=any coffee"
    - "check_state is c"
    - "bringing bring dp | theme=it->any coffee | beneficiary=to Anna"
    - "bringing bring dn | beneficiary=her | theme=a juice"
  note: "heating is not a task type"
- id: ha-0155
  text: "Put the keys on the shoe rack if they are on the kitchen table, and then switch off the radio."
  tasks:
    - "placing Put dp | theme=the keys | goal=on the shoe rack"
    - "check_state are c | theme=they->the keys | location=on the kitchen table"
    - "switching switch s | state=off | theme=the radio"
  note: "condition after the dependent, then a sequential task"
- id: ha-0156
  text: "As soon as you've brought me the glasses, go and switch the lamp off in the bedroom."
  tasks:
    - "bringing brought s | beneficiary=me | theme=the glasses"
    - "motion go s"
    - "switching switch s | theme=the lamp | state=off | location=in the bedroom"
  note: "as soon as you've: past participle lexical unit"
- id: ha-0157
  text: "Check the living room for Tom's book and the bedroom too. If you find it, put it on his desk. If you can't find it anywhere, never mind."
  tasks:
    - "searching Check c | location=the living room | theme=Tom's book"
    - "searching find c | theme=it->Tom's book"
    - "placing put dp | theme=it->Tom's book | goal=on his desk"
    - "searching find c | theme=it->Tom's book"
- id: ha-0158
  text: "The bathroom light is on again. Switch it off and shut the bathroom door."
  tasks:
    - "switching Switch s | theme=it | state=off"
    - "closing shut s | theme=the bathroom door"
  note: "plain statement of fact: no test"
- id: ha-0159
  text: "the water bottle should be in the fridge, if it is, bring it to Priya in the garden; if it's not there grab the one on the counter and bring her that."
  tasks:
    - "check_state be c | theme=the water bottle | location=in the fridge"
    - "check_state is c | theme=it->the water bottle"
    - "bringing bring dp | theme=it->the water bottle | beneficiary=to Priya | goal=in the garden"
    - "check_state 's c | theme=it->the water bottle | location=there->in the fridge"
    - "taking grab dn | theme=the one on the counter"
    - "bringing bring dn | beneficiary=her | theme=that->the one on the counter"
  note: "hedge, both branches, two dependents in the else branch"
- id: ha-0160
  text: "Go to the kitchen, get an apple from the counter, wash it, and give it to the kids in the living room."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "taking get s | theme=an apple | source=from the counter"
    - "bringing give s | theme=it->an apple | beneficiary=to the kids | goal=in the living room"
  note: "washing is not a task type"
- id: ha-0161
  text: "If there's a towel on the bathroom shelf take it to the bedroom, if there is not one, look in the wardrobe."
  tasks:
    - "check_state 's c | theme=a towel | location=on the bathroom shelf"
    - "bringing take dp | theme=it->a towel | goal=to the bedroom"
    - "check_state is c | theme=one->a towel"
    - "searching look dn | location=in the wardrobe"
  note: "restated existential test merges"
- id: ha-0162
  text: "When grandma wakes up, bring her the medicine and a glass of water."
  tasks:
    - "bringing bring s | beneficiary=her | theme=the medicine and a glass of water"
  note: "waking is not a robot test"
- id: ha-0163
  text: "Is the front door closed? If it's not, close it, and either way switch off the hallway light and come to the bedroom."
  tasks:
    - "check_state Is c | theme=the front door | state=closed"
    - "check_state 's c | theme=it->the front door"
    - "closing close dn | theme=it->the front door"
    - "switching switch s | state=off | theme=the hallway light"
    - "motion come s | goal=to the bedroom"
- id: ha-0164
  text: "I think the phone's on the sofa. Pick it up and set it on the coffee table please."
  tasks:
    - "check_state 's c | theme=the phone | location=on the sofa"
    - "taking Pick dp | theme=it->the phone"
    - "placing set dp | theme=it->the phone | goal=on the coffee table"
  note: "contracted copula in a hedge"
- id: ha-0165
  text: "Go into the lounge and look around for the remote. Once you have found it, switch off the tv with it and then put the remote on the bookshelf."
  tasks:
    - "motion Go s | goal=into the lounge"
    - "searching look c | theme=the remote"
    - "searching found c | theme=it->the remote"
    - "switching switch dp | state=off | theme=the tv"
    - "placing put dp | theme=the remote | goal=on the bookshelf"
- id: ha-0166
  text: "Luis is coming over later. Open the front door for him when he knocks, take his coat and put it in the wardrobe."
  tasks:
    - "opening Open s | theme=the front door | beneficiary=for him"
    - "taking take s | theme=his coat"
    - "placing put s | theme=it->his coat | goal=in the wardrobe"
- id: ha-0167
  text: "If you see the juice in the fridge, bring it to me. And if you see the milk, bring that too."
  tasks:
    - "searching see c | theme=the juice | location=in the fridge"
    - "bringing bring dp | theme=it->the juice | beneficiary=to me"
    - "searching see c | theme=the milk"
    - "bringing bring dp | theme=that->the milk"
  note: "two independent searches, the themes differ so they do not merge"
- id: ha-0168
  text: "Switch on the kettle, and while it heats up, get the mug from the cupboard and put it next to the kettle."
  tasks:
    - "switching Switch s | state=on | theme=the kettle"
    - "taking get s | theme=the mug | source=from the cupboard"
    - "placing put s | theme=it->the mug | goal=next to the kettle"
- id: ha-0169
  text: "Could you see whether the light in the bathroom is off and if it is not, switch it off, thanks"
  tasks:
    - "check_state see c | theme=the light in the bathroom | state=off"
    - "check_state is@2 c | theme=it->the light in the bathroom"
    - "switching switch dn | theme=it->the light in the bathroom | state=off"
  note: "restated negative test merges into the see test"
- id: ha-0170
  text: "Take the empty water bottle from the desk, throw it in the recycling, then get a full one from the fridge and leave it on the desk for me."
  tasks:
    - "taking Take s | theme=the empty water bottle | source=from the desk"
    - "taking get s | theme=a full one | source=from the fridge"
    - "placing leave s | theme=it->a full one | goal=on the desk | beneficiary=for me"
  note: "throwing is not a task type"
- id: ha-0171
  text: "Go to the kitchen. If the radio is on, turn it down, no, turn it off actually. Then open the window."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "check_state is c | theme=the radio | state=on"
    - "switching turn@2 dp | theme=it->the radio | state=off"
    - "opening open s | theme=the window"
  note: "self-correction: only the corrected request is a task"
- id: ha-0172
  text: "bring Tom his notebook from the desk, and if his pen is there as well, bring that too."
  tasks:
    - "bringing bring s | beneficiary=Tom | theme=his notebook | source=from the desk"
    - "check_state is c | theme=his pen | location=there->from the desk"
    - "bringing bring dp | theme=that->his pen"
- id: ha-0173
  text: "Look for the fan remote in the bedroom and if you find it switch the fan off. If you can't find it, switch the fan off at the plug."
  tasks:
    - "searching Look c | theme=the fan remote | location=in the bedroom"
    - "searching find c | theme=it->the fan remote"
    - "switching switch dp | theme=the fan | state=off"
    - "searching find c | theme=it->the fan remote"
    - "switching switch dn | theme=the fan | state=off"
  note: "same action in both branches"
- id: ha-0174
  text: "Please get the towel from the bathroom then get the glasses from the nightstand, and bring them both to grandma"
  tasks:
    - "taking get s | theme=the towel | source=from the bathroom"
    - "taking get s | theme=the glasses | source=from the nightstand"
    - "bringing bring s | theme=them | beneficiary=to grandma"
  note: "them refers to both objects"
- id: ha-0175
  text: "Can you open the cupboard and see if there is a clean mug? If there is one, fill it with coffee and bring it to me; if not, take the red mug from the desk."
  tasks:
    - "opening open s | theme=the cupboard"
    - "check_state see c | theme=a clean mug"
    - "check_state is@2 c | theme=one->a clean mug"
    - "bringing bring dp | theme=it->a clean mug | beneficiary=to me"
    - "taking take dn | theme=the red mug | source=from the desk"
  note: "if there is one merges; filling is not a task type"
