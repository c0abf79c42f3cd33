# Hand-written corpus A, part 3: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0081
  text: "Could you verify that the oven is switched off? If it is still on, turn it off right away and open the kitchen window."
  tasks:
    - "check_state verify s | theme=the oven | state=off"
    - "check_state is@2 c | theme=it->the oven | state=on"
    - "switching turn dp | theme=it->the oven | state=off"
    - "opening open dp | theme=the kitchen window"
  note: "verify; the restated test has the opposite state, so it is a new condition and carries the branch"
- id: ha-0082
  text: "I guess the pen is somewhere on my desk. Get it for me, and if it's not there, bring me a pencil from the kitchen drawer."
  tasks:
    - "check_state is c | theme=the pen | location=on my desk"
    - "bringing Get dp | theme=it->the pen | beneficiary=for me"
    - "check_state 's c | theme=it->the pen | location=there->on my desk"
    - "bringing bring dn | beneficiary=me | theme=a pencil | source=from the kitchen drawer"
  note: "I guess hedge, restated negative condition"
- id: ha-0083
  text: "Head to the bathroom, grab a clean towel off the shelf, and give it to the kids, they're in the bedroom. After that, turn the light in the hallway off."
  tasks:
    - "motion Head s | goal=to the bathroom"
    - "taking grab s | theme=a clean towel | source=off the shelf"
    - "bringing give s | theme=it->a clean towel | beneficiary=to the kids"
    - "switching turn s | theme=the light | location=in the hallway | state=off"
- id: ha-0084
  text: "if you find the remote on the sofa give it to Tom if you dont find it there search under the coffee table and if that fails ask Anna"
  tasks:
    - "searching find c | theme=the remote | location=on the sofa"
    - "bringing give dp | theme=it->the remote | beneficiary=to Tom"
    - "searching find c | theme=it->the remote | location=there->on the sofa"
    - "searching search dn | location=under the coffee table"
  note: "run-on with no punctuation; asking is not a task type"
- id: ha-0085
  text: "Open the front door for grandma and then shut it behind her."
  tasks:
    - "opening Open s | theme=the front door | beneficiary=for grandma"
    - "closing shut s | theme=it->the front door"
- id: ha-0086
  text: "My keys are probably in the kitchen. Go there, and if they are on the table bring them to me. If they're not on the table, look on the counter."
  tasks:
    - "check_state are c | theme=My keys | location=in the kitchen"
    - "motion Go s | goal=there->in the kitchen"
    - "check_state are c | theme=they->My keys | location=on the table"
    - "bringing bring dp | theme=them->My keys | beneficiary=to me"
    - "check_state 're c | theme=they->My keys | location=on the table"
    - "searching look dn | location=on the counter"
  note: "hedge with no dependents of its own, a second test that is restated"
- id: ha-0087
  text: "Bring grandma her glasses, they should be on the nightstand, otherwise they might be in the bathroom."
  tasks:
    - "bringing Bring dp | beneficiary=grandma | theme=her glasses"
    - "check_state be c | theme=they->her glasses | location=on the nightstand"
    - "check_state be c | theme=they->her glasses | location=in the bathroom"
  note: "second hedge as the else branch"
- id: ha-0088
  text: "When you're done in the kitchen, go to the living room and close the curtains. Oh, and switch off the tv if it is on."
  tasks:
    - "motion go s | goal=to the living room"
    - "closing close s | theme=the curtains"
    - "switching switch dp | state=off | theme=the tv"
    - "check_state is c | theme=it->the tv | state=on"
- id: ha-0089
  text: "please get me a glass of juice from the fridge, and if there is not any juice, bring me some water instead"
  tasks:
    - "bringing get dp | beneficiary=me | theme=a glass of juice | source=from the fridge"
    - "check_state is c | theme=any juice"
    - "bringing bring dn | beneficiary=me | theme=some water"
  note: "the test comes after the first request; 'instead' makes the get its other branch"
- id: ha-0090
  text: "Check whether my laptop is plugged in. If it is not, take it from the desk and put it on the coffee table."
  tasks:
    - "check_state Check c | theme=my laptop | state=plugged in"
    - "check_state is@2 c | theme=it->my laptop"
    - "taking take dn | theme=it->my laptop | source=from the desk"
    - "placing put dn | theme=it->my laptop | goal=on the coffee table"
  note: "restated negative condition, two dependents"
- id: ha-0091
  text: "Could you come here for a second? Then go to Priya's room and hand her this letter."
  tasks:
    - "motion come s | goal=here"
    - "motion go s | goal=to Priya's room"
    - "bringing hand s | beneficiary=her | theme=this letter"
- id: ha-0092
  text: "If the cupboard is closed, open it and get out the coffee, and if it is already open just take the coffee."
  tasks:
    - "check_state is c | theme=the cupboard | state=closed"
    - "opening open dp | theme=it->the cupboard"
    - "taking get dp | theme=the coffee"
    - "check_state is c | theme=it->the cupboard | state=open"
    - "taking take dp | theme=the coffee"
- id: ha-0093
  text: "The towel is in the bathroom. Bring it to me and then switch the fan in the bedroom off."
  tasks:
    - "bringing Bring s | theme=it | beneficiary=to me"
    - "switching switch s | theme=the fan | location=in the bedroom | state=off"
  note: "plain statement, no test"
- id: ha-0094
  text: "I think the radio is still on in the kitchen, can you go turn it off, and close the fridge while you're there."
  tasks:
    - "check_state is c | theme=the radio | state=on | location=in the kitchen"
    - "motion go dp"
    - "switching turn dp | theme=it->the radio | state=off"
    - "closing close s | theme=the fridge"
  note: "hedge; the last request does not depend on it"
- id: ha-0095
  text: "Look for the phone in the living room. If you can find it, bring it to mom. If you cannot find it there, search the bedroom, and if it is not there either, give up and tell me."
  tasks:
    - "searching Look c | theme=the phone | location=in the living room"
    - "searching find c | theme=it->the phone"
    - "bringing bring dp | theme=it->the phone | beneficiary=to mom"
    - "searching find c | theme=it->the phone | location=there->in the living room"
    - "searching search dn | location=the bedroom"
    - "check_state is c | theme=it->the phone | location=there@2->the bedroom"
  note: "a third test about the second place"
- id: ha-0096
  text: "Pick up the dirty clothes from the bedroom floor, carry them to the laundry basket and drop them in."
  tasks:
    - "taking Pick s | theme=the dirty clothes | source=from the bedroom floor"
    - "bringing carry s | theme=them->the dirty clothes | goal=to the laundry basket"
    - "placing drop s | theme=them->the dirty clothes"
- id: ha-0097
  text: "as soon as Tom comes home switch on the hallway light and open the front door"
  tasks:
    - "switching switch s | state=on | theme=the hallway light"
    - "opening open s | theme=the front door"
  note: "temporal trigger on a person, not annotated as a test"
- id: ha-0098
  text: "Is the bedroom window open? Close it if so. Then turn on the heater."
  tasks:
    - "check_state Is c | theme=the bedroom window | state=open"
    - "closing Close dp | theme=it->the bedroom window"
    - "switching turn s | state=on | theme=the heater"
- id: ha-0099
  text: "Put the book back on the bookshelf, unless Anna is still reading it, in which case leave it on the sofa."
  tasks:
    - "placing Put dn | theme=the book | goal=on the bookshelf"
    - "check_state is c | theme=Anna | state=reading"
    - "placing leave dp | theme=it->the book | goal=on the sofa"
  note: "unless governs the first task, the in which case clause is the positive branch"
- id: ha-0100
  text: "go to the kitchen and see if there is coffee. if there is, pour some and bring it to dad in the lounge. if not, make him a tea, or just bring him water."
  tasks:
    - "motion go s | goal=to the kitchen"
    - "check_state see c | theme=coffee"
    - "check_state is@2 c"
    - "bringing bring dp | theme=it->coffee | beneficiary=to dad | goal=in the lounge"
    - "bringing bring dn | beneficiary=him | theme=water"
  note: "pouring and making are not task types"
- id: ha-0101
  text: "Anna's phone might be in the hallway. If you spot it, take it to her, she's in the garden."
  tasks:
    - "check_state be c | theme=Anna's phone | location=in the hallway"
    - "searching spot c | theme=it->Anna's phone"
    - "bringing take dp | theme=it->Anna's phone | beneficiary=to her"
- id: ha-0102
  text: "Turn right at the end of the hallway, go into the bathroom and switch on the light."
  tasks:
    - "motion Turn s | direction=right | path=at the end of the hallway"
    - "motion go s | goal=into the bathroom"
    - "switching switch s | state=on | theme=the light"
- id: ha-0103
  text: "would you please close the kitchen drawer and the cupboard, they are both open, and then shut the fridge as well"
  tasks:
    - "closing close s | theme=the kitchen drawer and the cupboard"
    - "closing shut s | theme=the fridge"
  note: "plain statement in the middle is context"
- id: ha-0104
  text: "In case it gets dark before I'm back, switch on the lamp in the living room and close the blinds."
  tasks:
    - "check_state gets c | state=dark"
    - "switching switch dp | state=on | theme=the lamp | location=in the living room"
    - "closing close dp | theme=the blinds"
  note: "in case with a change-of-state predicate"
- id: ha-0105
  text: "Can you get the milk out of the fridge and put it on the kitchen table? If it's empty, throw it away and bring me the juice instead."
  tasks:
    - "taking get s | theme=the milk | source=out of the fridge"
    - "placing put s | theme=it->the milk | goal=on the kitchen table"
    - "check_state 's c | theme=it->the milk | state=empty"
    - "bringing bring dp | beneficiary=me | theme=the juice"
  note: "throwing away is not a task type"
- id: ha-0106
  text: "Go to the kitchen, if the coffee is hot bring me a cup, if it is cold switch on the kettle, and either way close the cupboard."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "check_state is c | theme=the coffee | state=hot"
    - "bringing bring dp | beneficiary=me | theme=a cup"
    - "check_state is c | theme=it->the coffee | state=cold"
    - "switching switch dp | state=on | theme=the kettle"
    - "closing close s | theme=the cupboard"
  note: "two tests with different states, then a task for either way"
- id: ha-0107
  text: "If Tom's keys are not on the shoe rack, look in his coat pocket."
  tasks:
    - "check_state are c | theme=Tom's keys | location=on the shoe rack"
    - "searching look dn | location=in his coat pocket"
- id: ha-0108
  text: "Grab me the notebook from the desk, and if there's a pen lying around, bring that too."
  tasks:
    - "bringing Grab s | beneficiary=me | theme=the notebook | source=from the desk"
    - "check_state 's c | theme=a pen"
    - "bringing bring dp | theme=that->a pen"
- id: ha-0109
  text: "Please go to the kitchen, open the fridge and check if we have milk. If we do, bring me the milk, and if we don't, close the fridge and come back."
  tasks:
    - "motion go s | goal=to the kitchen"
    - "opening open s | theme=the fridge"
    - "check_state check c | theme=milk"
    - "bringing bring dp | beneficiary=me | theme=the milk"
    - "closing close dn | theme=the fridge"
    - "motion come dn"
  note: "if we do / if we don't carry no task"
- id: ha-0110
  text: "Deliver this package to Luis in the living room, and if he's not there leave it on the coffee table."
  tasks:
    - "bringing Deliver s | theme=this package | beneficiary=to Luis | goal=in the living room"
    - "check_state 's c | theme=he | location=there->in the living room"
    - "placing leave dn | theme=it->this package | goal=on the coffee table"
- id: ha-0111
  text: "First switch the fan off, then close the bedroom window, then go to the kitchen, then switch the radio on, and finally bring me a glass of water."
  tasks:
    - "switching switch s | theme=the fan | state=off"
    - "closing close s | theme=the bedroom window"
    - "motion go s | goal=to the kitchen"
    - "switching switch s | theme=the radio | state=on"
    - "bringing bring s | beneficiary=me | theme=a glass of water"
  note: "long plain sequence with then and finally"
- id: ha-0112
  text: "See if the kids left the tv on, turn it off if they did and then close the living room door."
  tasks:
    - "check_state See c | theme=the tv | state=on"
    - "switching turn dp | theme=it->the tv | state=off"
    - "closing close s | theme=the living room door"
- id: ha-0113
  text: "find my red mug, its either on my desk or in the kitchen, and put it in the dishwasher"
  tasks:
    - "searching find s | theme=my red mug"
    - "placing put s | theme=it->my red mug | goal=in the dishwasher"
  note: "context clause with typo its; plain find then put"
- id: ha-0114
  text: "The door to the balcony is open, please close it. And if it's raining, bring the cushions inside."
  tasks:
    - "closing close s | theme=it"
    - "check_state 's c | state=raining"
    - "bringing bring dp | theme=the cushions | goal=inside"
- id: ha-0115
  text: "Hey, could you bring me the towel? It's in the bathroom, on the shelf I think."
  tasks:
    - "bringing bring dp | beneficiary=me | theme=the towel"
    - "check_state 's c | theme=It->the towel | location=in the bathroom"
  note: "hedge after the request, I think at the end"
- id: ha-0116
  text: "Could you move to the kitchen table, pick up the cup and the apple, and carry them to my bedside table"
  tasks:
    - "motion move s | goal=to the kitchen table"
    - "taking pick s | theme=the cup and the apple"
    - "bringing carry s | theme=them->the cup and the apple | goal=to my bedside table"
- id: ha-0117
  text: "If the bathroom cabinet is open close it; if not, leave it alone and just switch off the light."
  tasks:
    - "check_state is c | theme=the bathroom cabinet | state=open"
    - "closing close dp | theme=it->the bathroom cabinet"
    - "switching switch dn | state=off | theme=the light"
- id: ha-0118
  text: "switch on the fan in the bedroom as long as the window is closed, otherwise do nothing"
  tasks:
    - "switching switch dp | state=on | theme=the fan | location=in the bedroom"
    - "check_state is c | theme=the window | state=closed"
- id: ha-0119
  text: "Put the towel in the laundry basket, switch on the washing machine, and after that check whether the bathroom window is shut."
  tasks:
    - "placing Put s | theme=the towel | goal=in the laundry basket"
    - "switching switch s | state=on | theme=the washing machine"
    - "check_state check s | theme=the bathroom window | state=shut"
  note: "a test with no dependents is sequential"
- id: ha-0120
  text: "I'd like to read in bed. Could you bring my book from the bookshelf to the bedroom and turn on the lamp there"
  tasks:
    - "bringing bring s | theme=my book | source=from the bookshelf | goal=to the bedroom"
    - "switching turn s | state=on | theme=the lamp | location=there->to the bedroom"
