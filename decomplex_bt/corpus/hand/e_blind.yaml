# e_blind.yaml (he-* ids): 150 instructions written blind -- by a writer who had
# not seen the rest of the corpus, the generator or its vocabulary, only
# docs/interpretation.md and the corpus README conventions -- to measure the shipped models
# on unseen wording. This is an evaluation set: do not paraphrase these
# sentences into training data or copy their wording into the generator.
#
# he-0001..he-0040 and a few later ones are single-task; the rest are complex
# (2-5 tasks): sequences, condition first, condition after its dependents,
# negative branches, restated conditions that merge, conditions in another
# sentence, hedged statements, questions as conditions, context sentences,
# negated requests and two conditions in one instruction.

- id: he-0001
  text: "Could you bring me the TV remote?"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the TV remote"
- id: he-0002
  text: "go into the kitchen"
  tasks:
    - "motion go s | goal=into the kitchen"
- id: he-0003
  text: "pls turn off the lights in the hallway"
  tasks:
    - "switching turn s | state=off | theme=the lights | location=in the hallway"
- id: he-0004
  text: "Grab my sweater from the couch."
  tasks:
    - "taking Grab s | theme=my sweater | source=from the couch"
- id: he-0005
  text: "put the groceries on the kitchen counter please"
  tasks:
    - "placing put s | theme=the groceries | goal=on the kitchen counter"
- id: he-0006
  text: "Can you find my reading glasses?"
  tasks:
    - "searching find s | theme=my reading glasses"
- id: he-0007
  text: "Open the fridge door."
  tasks:
    - "opening Open s | theme=the fridge door"
- id: he-0008
  text: "shut the bathroom window"
  tasks:
    - "closing shut s | theme=the bathroom window"
- id: he-0009
  text: "Hey robot, would you mind switching the fan on in the bedroom?"
  tasks:
    - "switching switching s | theme=the fan | state=on | location=in the bedroom"
- id: he-0010
  text: "Give Grandma her pills."
  tasks:
    - "bringing Give s | beneficiary=Grandma | theme=her pills"
- id: he-0011
  text: "head to the garage"
  tasks:
    - "motion head s | goal=to the garage"
- id: he-0012
  text: "Hand me that towel"
  tasks:
    - "bringing Hand s | beneficiary=me | theme=that towel"
- id: he-0013
  text: "fetch the newspaper from the porch for dad"
  tasks:
    - "bringing fetch s | theme=the newspaper | source=from the porch | beneficiary=for dad"
- id: he-0014
  text: "I need you to pick up the dirty socks off the floor."
  tasks:
    - "taking pick s | theme=the dirty socks | source=off the floor"
- id: he-0015
  text: "Please locate the car keys."
  tasks:
    - "searching locate s | theme=the car keys"
- id: he-0016
  text: "could you put the kettle on, love"
  tasks:
    - "switching put s | theme=the kettle | state=on"
  note: "idiom: 'put the kettle on' switches the kettle on; not a placing (what a person means)"
- id: he-0017
  text: "Carry the laundry basket to the laundry room."
  tasks:
    - "bringing Carry s | theme=the laundry basket | goal=to the laundry room"
- id: he-0018
  text: "close the garage door pls"
  tasks:
    - "closing close s | theme=the garage door"
- id: he-0019
  text: "Could you start the dishwasher?"
  tasks:
    - "switching start s | theme=the dishwasher"
- id: he-0020
  text: "look for Emma's blue hairbrush in the bathroom"
  tasks:
    - "searching look s | theme=Emma's blue hairbrush | location=in the bathroom"
- id: he-0021
  text: "Deliver this envelope to Maria."
  tasks:
    - "bringing Deliver s | theme=this envelope | beneficiary=to Maria"
- id: he-0022
  text: "brign me a glass of water"
  tasks:
    - "bringing brign s | beneficiary=me | theme=a glass of water"
  note: "typo 'brign' for 'bring'"
- id: he-0023
  text: "Turn left."
  tasks:
    - "motion Turn s | direction=left"
- id: he-0024
  text: "open the blinds in the living room, it's too dark in here"
  tasks:
    - "opening open s | theme=the blinds | location=in the living room"
  note: "the second clause only gives the reason: no task"
- id: he-0025
  text: "Set the vase down on the dining table."
  tasks:
    - "placing Set s | theme=the vase | goal=on the dining table"
- id: he-0026
  text: "can u switch off teh tv"
  tasks:
    - "switching switch s | state=off | theme=teh tv"
  note: "typo 'teh'"
- id: he-0027
  text: "Take the cat's food bowl out of the cupboard."
  tasks:
    - "taking Take s | theme=the cat's food bowl | source=out of the cupboard"
- id: he-0028
  text: "Come to the bedroom please."
  tasks:
    - "motion Come s | goal=to the bedroom"
- id: he-0029
  text: "search the garage for my drill"
  tasks:
    - "searching search s | location=the garage | theme=my drill"
- id: he-0030
  text: "Leave the umbrella by the front door."
  tasks:
    - "placing Leave s | theme=the umbrella | goal=by the front door"
- id: he-0031
  text: "I'd like you to check whether the back door is locked."
  tasks:
    - "check_state check s | theme=the back door | state=locked"
- id: he-0032
  text: "Power off the printer in the office."
  tasks:
    - "switching Power s | state=off | theme=the printer | location=in the office"
- id: he-0033
  text: "Get Lucas his school bag."
  tasks:
    - "bringing Get s | beneficiary=Lucas | theme=his school bag"
- id: he-0034
  text: "drop the mail on my desk"
  tasks:
    - "placing drop s | theme=the mail | goal=on my desk"
- id: he-0035
  text: "Open the oven door"
  tasks:
    - "opening Open s | theme=the oven door"
- id: he-0036
  text: "collect the empty bottles from the balcony"
  tasks:
    - "taking collect s | theme=the empty bottles | source=from the balcony"
- id: he-0037
  text: "Would you close the curtains in Sophie's room"
  tasks:
    - "closing close s | theme=the curtains | location=in Sophie's room"
- id: he-0038
  text: "walk to the front door"
  tasks:
    - "motion walk s | goal=to the front door"
- id: he-0039
  text: "Bring the laptop charger to the living room."
  tasks:
    - "bringing Bring s | theme=the laptop charger | goal=to the living room"
- id: he-0040
  text: "take the plates to the kitchen"
  tasks:
    - "bringing take s | theme=the plates | goal=to the kitchen"
  note: "'take X to PLACE' carries X there: bringing, not taking (what a person means)"
- id: he-0041
  text: "Go to the kitchen and bring me a banana."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "bringing bring s | beneficiary=me | theme=a banana"
- id: he-0042
  text: "pick up the toys from the hallway floor and put them in the red box"
  tasks:
    - "taking pick s | theme=the toys | source=from the hallway floor"
    - "placing put s | theme=them->the toys | goal=in the red box"
- id: he-0043
  text: "First open the window, then switch on the fan."
  tasks:
    - "opening open s | theme=the window"
    - "switching switch s | state=on | theme=the fan"
- id: he-0044
  text: "Take the wet towels out of the washing machine. After that, put them on the drying rack on the balcony."
  tasks:
    - "taking Take s | theme=the wet towels | source=out of the washing machine"
    - "placing put s | theme=them->the wet towels | goal=on the drying rack on the balcony"
- id: he-0045
  text: "go upstairs, find my phone and bring it down to me"
  tasks:
    - "motion go s | goal=upstairs"
    - "searching find s | theme=my phone"
    - "bringing bring s | theme=it->my phone | beneficiary=to me"
- id: he-0046
  text: "Could you turn off the stove and then close the kitchen door"
  tasks:
    - "switching turn s | state=off | theme=the stove"
    - "closing close s | theme=the kitchen door"
- id: he-0047
  text: "I'm freezing. Could you shut the window in the living room and turn the heater on?"
  tasks:
    - "closing shut s | theme=the window | location=in the living room"
    - "switching turn s | theme=the heater | state=on"
- id: he-0048
  text: "grab a beer from the fridge, bring it out to Jake"
  tasks:
    - "taking grab s | theme=a beer | source=from the fridge"
    - "bringing bring s | theme=it->a beer | beneficiary=to Jake"
- id: he-0049
  text: "Open the front door, go outside and pick up the package from the doormat."
  tasks:
    - "opening Open s | theme=the front door"
    - "motion go s | goal=outside"
    - "taking pick s | theme=the package | source=from the doormat"
- id: he-0050
  text: "Fetch my slippers from the bedroom and then switch off the bedroom light"
  tasks:
    - "bringing Fetch s | theme=my slippers | source=from the bedroom"
    - "switching switch s | state=off | theme=the bedroom light"
- id: he-0051
  text: "move to the dining room, take the salt shaker off the table and give it to Grandpa"
  tasks:
    - "motion move s | goal=to the dining room"
    - "taking take s | theme=the salt shaker | source=off the table"
    - "bringing give s | theme=it->the salt shaker | beneficiary=to Grandpa"
- id: he-0052
  text: "Switch on the coffee machine. After that, bring me my mug from the dishwasher."
  tasks:
    - "switching Switch s | state=on | theme=the coffee machine"
    - "bringing bring s | beneficiary=me | theme=my mug | source=from the dishwasher"
- id: he-0053
  text: "close the fridge door, someone left it open again"
  tasks:
    - "closing close s | theme=the fridge door"
  note: "the second clause is context (a report, not a hedge): no task"
- id: he-0054
  text: "Pick up the remote from the floor, put it on the coffee table, and turn off the TV."
  tasks:
    - "taking Pick s | theme=the remote | source=from the floor"
    - "placing put s | theme=it->the remote | goal=on the coffee table"
    - "switching turn s | state=off | theme=the TV"
- id: he-0055
  text: "Search the kitchen for the scissors and hand them to Olivia"
  tasks:
    - "searching Search s | location=the kitchen | theme=the scissors"
    - "bringing hand s | theme=them->the scissors | beneficiary=to Olivia"
- id: he-0056
  text: "open the dryer, take out the clothes and carry them to my bedroom"
  tasks:
    - "opening open s | theme=the dryer"
    - "taking take s | theme=the clothes"
    - "bringing carry s | theme=them->the clothes | goal=to my bedroom"
- id: he-0057
  text: "Go to the bathroom, grab the first aid kit and bring it to me in the garden. Quickly please, Ben cut his finger."
  tasks:
    - "motion Go s | goal=to the bathroom"
    - "taking grab s | theme=the first aid kit"
    - "bringing bring s | theme=it->the first aid kit | beneficiary=to me | goal=in the garden"
- id: he-0058
  text: "If the kitchen light is on, turn it off."
  tasks:
    - "check_state is c | theme=the kitchen light | state=on"
    - "switching turn dp | theme=it->the kitchen light | state=off"
- id: he-0059
  text: "if the front door is open close it"
  tasks:
    - "check_state is c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
- id: he-0060
  text: "If you find my wallet, bring it to me."
  tasks:
    - "searching find c | theme=my wallet"
    - "bringing bring dp | theme=it->my wallet | beneficiary=to me"
- id: he-0061
  text: "If the bathtub is full, switch off the water heater."
  tasks:
    - "check_state is c | theme=the bathtub | state=full"
    - "switching switch dp | state=off | theme=the water heater"
- id: he-0062
  text: "In case the baby's door is closed, open it a little."
  tasks:
    - "check_state is c | theme=the baby's door | state=closed"
    - "opening open dp | theme=it->the baby's door"
- id: he-0063
  text: "Provided the dishwasher is done, take the clean glasses out and put them in the cupboard above the sink."
  tasks:
    - "check_state is c | theme=the dishwasher | state=done"
    - "taking take dp | theme=the clean glasses"
    - "placing put dp | theme=them->the clean glasses | goal=in the cupboard above the sink"
- id: he-0064
  text: "if there's milk in the fridge bring me a glass"
  tasks:
    - "check_state 's c | theme=milk | location=in the fridge"
    - "bringing bring dp | beneficiary=me | theme=a glass"
  note: "'a glass' means a glass of that milk; no pro-form, so no co-reference marked"
- id: he-0065
  text: "Go to the kitchen and if the oven is still on, switch it off"
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "check_state is c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
- id: he-0066
  text: "Should you find the dog's leash, leave it by the front door."
  tasks:
    - "searching find c | theme=the dog's leash"
    - "placing leave dp | theme=it->the dog's leash | goal=by the front door"
- id: he-0067
  text: "Once the washing machine is finished, open its door and take the laundry out."
  tasks:
    - "check_state is c | theme=the washing machine | state=finished"
    - "opening open dp | theme=its door"
    - "taking take dp | theme=the laundry"
- id: he-0068
  text: "If the cat's water bowl is empty, bring it to the kitchen sink."
  tasks:
    - "check_state is c | theme=the cat's water bowl | state=empty"
    - "bringing bring dp | theme=it->the cat's water bowl | goal=to the kitchen sink"
- id: he-0069
  text: "if u find any dirty cups in the living room take them to the kitchen"
  tasks:
    - "searching find c | theme=any dirty cups | location=in the living room"
    - "bringing take dp | theme=them->any dirty cups | goal=to the kitchen"
  note: "'take them to the kitchen' carries them there: bringing"
- id: he-0070
  text: "If the garage door is open, go to the garage and close it."
  tasks:
    - "check_state is c | theme=the garage door | state=open"
    - "motion go dp | goal=to the garage"
    - "closing close dp | theme=it->the garage door"
- id: he-0071
  text: "Bring me my phone if you can find it."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=my phone"
    - "searching find c | theme=it->my phone"
- id: he-0072
  text: "turn the porch light on if it's dark outside"
  tasks:
    - "switching turn dp | theme=the porch light | state=on"
    - "check_state 's c | theme=it | state=dark | location=outside"
  note: "'it' is expletive (the weather), not the porch light: no co-reference; the conventions do not say how to annotate an expletive subject, so it is the theme as written"
- id: he-0073
  text: "Close the bedroom window if it is open."
  tasks:
    - "closing Close dp | theme=the bedroom window"
    - "check_state is c | theme=it->the bedroom window | state=open"
- id: he-0074
  text: "Bring the kids' jackets down from their room unless they're already in the hallway."
  tasks:
    - "bringing Bring dn | theme=the kids' jackets | source=from their room"
    - "check_state 're c | theme=they->the kids' jackets | location=in the hallway"
- id: he-0075
  text: "grab me a clean towel if there's one in the bathroom cupboard"
  tasks:
    - "bringing grab dp | beneficiary=me | theme=a clean towel"
    - "check_state 's c | theme=one->a clean towel | location=in the bathroom cupboard"
  note: "'grab me X' is 'bring me X': bringing"
- id: he-0076
  text: "Put the leftovers in the fridge if they are cold."
  tasks:
    - "placing Put dp | theme=the leftovers | goal=in the fridge"
    - "check_state are c | theme=they->the leftovers | state=cold"
- id: he-0077
  text: "Bring me the big umbrella if you find it in the car."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the big umbrella"
    - "searching find c | theme=it->the big umbrella | location=in the car"
- id: he-0078
  text: "switch off the heater in Mia's room if she's asleep"
  tasks:
    - "switching switch dp | state=off | theme=the heater | location=in Mia's room"
    - "check_state 's@2 c | theme=she | state=asleep"
  note: "'she' is Mia, who is no argument (only 'Mia's room' is): no co-reference marked"
- id: he-0079
  text: "Take the pizza out of the oven if it's ready and put it on the counter"
  tasks:
    - "taking Take dp | theme=the pizza | source=out of the oven"
    - "check_state 's c | theme=it->the pizza | state=ready"
    - "placing put dp | theme=it->the pizza | goal=on the counter"
  note: "'and' after the condition continues the branch: the put happens only when the pizza is ready"
- id: he-0080
  text: "grab the towels off the line and bring them inside if they're dry"
  tasks:
    - "taking grab dp | theme=the towels | source=off the line"
    - "bringing bring dp | theme=them->the towels | goal=inside"
    - "check_state 're c | theme=they->the towels | state=dry"
  note: "the condition covers both tasks joined by 'and' (the writer means: only take dry towels)"
- id: he-0081
  text: "Close the curtains and turn on the reading lamp if it's off."
  tasks:
    - "closing Close s | theme=the curtains"
    - "switching turn dp | state=on | theme=the reading lamp"
    - "check_state 's c | theme=it->the reading lamp | state=off"
  note: "the condition covers only the last task ('it' is the lamp); the curtains are closed in any case"
- id: he-0082
  text: "If the coffee is still hot, bring it to me, otherwise put it in the microwave."
  tasks:
    - "check_state is c | theme=the coffee | state=hot"
    - "bringing bring dp | theme=it->the coffee | beneficiary=to me"
    - "placing put dn | theme=it->the coffee | goal=in the microwave"
- id: he-0083
  text: "Look for my keys in the kitchen. If you can't find them there, check the coat pockets."
  tasks:
    - "searching Look c | theme=my keys | location=in the kitchen"
    - "searching find c | theme=them->my keys | location=there->in the kitchen"
    - "searching check dn | location=the coat pockets"
- id: he-0084
  text: "Is the dryer done? If so, take out the clothes and put them on my bed, otherwise switch it on again."
  tasks:
    - "check_state Is c | theme=the dryer | state=done"
    - "taking take dp | theme=the clothes"
    - "placing put dp | theme=them->the clothes | goal=on my bed"
    - "switching switch dn | theme=it->the dryer | state=on"
- id: he-0085
  text: "try to find the spare batteries in the drawer; if you cant, bring me a candle"
  tasks:
    - "searching find c | theme=the spare batteries | location=in the drawer"
    - "bringing bring dn | beneficiary=me | theme=a candle"
  note: "'cant' without apostrophe: bare 'if you can't', no task"
- id: he-0086
  text: "Turn on the heater unless the window is open."
  tasks:
    - "switching Turn dn | state=on | theme=the heater"
    - "check_state is c | theme=the window | state=open"
- id: he-0087
  text: "Unless the back door is locked, close it and switch on the porch light."
  tasks:
    - "check_state is c | theme=the back door | state=locked"
    - "closing close dn | theme=it->the back door"
    - "switching switch dn | state=on | theme=the porch light"
- id: he-0088
  text: "If you find the tape, bring it here. If you don't, look in the garage."
  tasks:
    - "searching find c | theme=the tape"
    - "bringing bring dp | theme=it->the tape | goal=here"
    - "searching look dn | location=in the garage"
  note: "'If you don't' read as the bare 'if not' (no task); the conventions list 'if you can't' but not 'if you don't'"
- id: he-0089
  text: "Check whether the stove is off and if it isn't, turn it off."
  tasks:
    - "check_state Check c | theme=the stove | state=off"
    - "check_state is@2 c | theme=it->the stove"
    - "switching turn dn | theme=it->the stove | state=off"
- id: he-0090
  text: "If Grandpa is awake, bring him his tea; if not, leave it on his nightstand."
  tasks:
    - "check_state is c | theme=Grandpa | state=awake"
    - "bringing bring dp | beneficiary=him->Grandpa | theme=his tea"
    - "placing leave dn | theme=it->his tea | goal=on his nightstand"
- id: he-0091
  text: "Find the cordless drill and bring it to me. If you can't find it, just bring the screwdriver."
  tasks:
    - "searching Find c | theme=the cordless drill"
    - "bringing bring dp | theme=it->the cordless drill | beneficiary=to me"
    - "searching find c | theme=it->the cordless drill"
    - "bringing bring dn | theme=the screwdriver"
- id: he-0092
  text: "If the lights in the garden are on, switch them off; otherwise leave them alone"
  tasks:
    - "check_state are c | theme=the lights in the garden | state=on"
    - "switching switch dp | theme=them->the lights in the garden | state=off"
  note: "'leave them alone' asks for no action: no placing task, the else branch is empty"
- id: he-0093
  text: "Bring me an ice pack from the freezer. Failing that, grab a bag of frozen peas."
  tasks:
    - "bringing Bring c | beneficiary=me | theme=an ice pack | source=from the freezer"
    - "bringing grab dn | theme=a bag of frozen peas"
  note: "the first bring is the condition (its success is the outcome, docs/annotation.md); 'grab' here means bring me: bringing"
- id: he-0094
  text: "If you can't find the remote on the sofa, look under the cushions; otherwise give it to Noah."
  tasks:
    - "searching find c | theme=the remote | location=on the sofa"
    - "searching look dn | location=under the cushions"
    - "bringing give dp | theme=it->the remote | beneficiary=to Noah"
- id: he-0095
  text: "See if the baby's asleep. If she is, close her door. If she isn't, bring me the baby monitor."
  tasks:
    - "check_state See c | theme=the baby | state=asleep"
    - "check_state is c | theme=she->the baby"
    - "closing close dp | theme=her door"
    - "check_state is c | theme=she->the baby"
    - "bringing bring dn | beneficiary=me | theme=the baby monitor"
- id: he-0096
  text: "Is there any orange juice in the fridge? If there is, bring me the carton. If not, bring me a bottle of water."
  tasks:
    - "check_state Is c | theme=any orange juice | location=in the fridge"
    - "check_state is c"
    - "bringing bring dp | beneficiary=me | theme=the carton"
    - "bringing bring dn | beneficiary=me | theme=a bottle of water"
  note: "'If there is' restates the question with no argument of its own and merges"
- id: he-0097
  text: "If the plants on the balcony are dry, open the balcony door; I'll water them later."
  tasks:
    - "check_state are c | theme=the plants on the balcony | state=dry"
    - "opening open dp | theme=the balcony door"
  note: "'I'll water them later' is context: no task"
- id: he-0098
  text: "Check if the iron is on. If it is, switch it off and put it on the shelf."
  tasks:
    - "check_state Check c | theme=the iron | state=on"
    - "check_state is@2 c | theme=it->the iron"
    - "switching switch dp | theme=it->the iron | state=off"
    - "placing put dp | theme=it->the iron | goal=on the shelf"
- id: he-0099
  text: "Look for the dog's ball in the garden, and if you find it, put it in his basket; if you can't find it, bring me his rope toy."
  tasks:
    - "searching Look c | theme=the dog's ball | location=in the garden"
    - "searching find c | theme=it->the dog's ball"
    - "placing put dp | theme=it->the dog's ball | goal=in his basket"
    - "searching find c | theme=it->the dog's ball"
    - "bringing bring dn | beneficiary=me | theme=his rope toy"
- id: he-0100
  text: "Can you see if the garage light is on? if it is switch it off"
  tasks:
    - "check_state see c | theme=the garage light | state=on"
    - "check_state is@2 c | theme=it->the garage light"
    - "switching switch dp | theme=it->the garage light | state=off"
- id: he-0101
  text: "Bring me the scissors from the craft drawer if they're there, and if they aren't, look in Ava's room."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the scissors | source=from the craft drawer"
    - "check_state 're c | theme=they->the scissors | location=there->from the craft drawer"
    - "check_state are c | theme=they->the scissors"
    - "searching look dn | location=in Ava's room"
  note: "'there' resolves to the earlier source 'from the craft drawer' (the only argument naming the place); 'if they aren't' restates and merges"
- id: he-0102
  text: "Is the oven on? If it is, turn it off."
  tasks:
    - "check_state Is c | theme=the oven | state=on"
    - "check_state is c | theme=it->the oven"
    - "switching turn dp | theme=it->the oven | state=off"
- id: he-0103
  text: "Find my earbuds, and if you find them, put them in my backpack."
  tasks:
    - "searching Find c | theme=my earbuds"
    - "searching find c | theme=them->my earbuds"
    - "placing put dp | theme=them->my earbuds | goal=in my backpack"
- id: he-0104
  text: "If you can't find the cat food in the pantry, look in the garage."
  tasks:
    - "searching find c | theme=the cat food | location=in the pantry"
    - "searching look dn | location=in the garage"
- id: he-0105
  text: "The TV might still be on. If so, turn it off."
  tasks:
    - "check_state be c | theme=The TV | state=on"
    - "switching turn dp | theme=it->The TV | state=off"
- id: he-0106
  text: "I think my glasses are on the bathroom sink. Can you bring them to me?"
  tasks:
    - "check_state are c | theme=my glasses | location=on the bathroom sink"
    - "bringing bring dp | theme=them->my glasses | beneficiary=to me"
  note: "hedged statement (conditional) followed by a request with no 'if so': the request is read as its positive branch, per the hedged-statement convention; a person would want the glasses brought even if they are elsewhere"
- id: he-0107
  text: "the back door may be open, if it is close it"
  tasks:
    - "check_state be c | theme=the back door | state=open"
    - "check_state is c | theme=it->the back door"
    - "closing close dp | theme=it->the back door"
- id: he-0108
  text: "Emma's lunchbox is probably still on the kitchen table. Could you take it to her? She's at the bus stop."
  tasks:
    - "check_state is c | theme=Emma's lunchbox | location=on the kitchen table"
    - "bringing take dp | theme=it->Emma's lunchbox | beneficiary=to her"
  note: "'probably' makes the first sentence hedged (conditional); 'She's at the bus stop' is context, no task; 'take it to her' is bringing"
- id: he-0109
  text: "My sister is visiting tomorrow. Open the guest room window and put fresh towels on the bed."
  tasks:
    - "opening Open s | theme=the guest room window"
    - "placing put s | theme=fresh towels | goal=on the bed"
- id: he-0110
  text: "The baby is sleeping in the nursery. Please don't open the door. Go turn the radio off in the kitchen instead."
  tasks:
    - "motion Go s"
    - "switching turn s | theme=the radio | state=off | location=in the kitchen"
  note: "context sentence and negated request carry no task; 'go turn': go is a motion of its own"
- id: he-0111
  text: "I'm pretty sure the garage door is open. Close it if it is."
  tasks:
    - "check_state is c | theme=the garage door | state=open"
    - "closing Close dp | theme=it->the garage door"
    - "check_state is c | theme=it->the garage door"
- id: he-0112
  text: "There might be some clean towels in the dryer. If there are, bring me one."
  tasks:
    - "check_state be c | theme=some clean towels | location=in the dryer"
    - "check_state are c"
    - "bringing bring dp | beneficiary=me | theme=one->some clean towels"
- id: he-0113
  text: "The kids just came home, so the front door is probably open. Please shut it."
  tasks:
    - "check_state is c | theme=the front door | state=open"
    - "closing shut dp | theme=it->the front door"
  note: "hedged statement ('probably') with the request after it read as its positive branch"
- id: he-0114
  text: "Is the washing machine finished? If it is, open it and take the laundry out."
  tasks:
    - "check_state Is c | theme=the washing machine | state=finished"
    - "check_state is c | theme=it->the washing machine"
    - "opening open dp | theme=it->the washing machine"
    - "taking take dp | theme=the laundry"
- id: he-0115
  text: "are the bedroom windows open? close them pls"
  tasks:
    - "check_state are c | theme=the bedroom windows | state=open"
    - "closing close dp | theme=them->the bedroom windows"
  note: "a question followed by a request without 'if so': a person means 'if they are, close them'"
- id: he-0116
  text: "Is there any bread in the bread box? If not, get the frozen loaf out of the freezer."
  tasks:
    - "check_state Is c | theme=any bread | location=in the bread box"
    - "taking get dn | theme=the frozen loaf | source=out of the freezer"
  note: "'get X out of Y' with no one to bring it to: taking"
- id: he-0117
  text: "hey is the porch light on? turn it off if it is, thanks"
  tasks:
    - "check_state is c | theme=the porch light | state=on"
    - "switching turn dp | theme=it->the porch light | state=off"
    - "check_state is c | theme=it->the porch light"
- id: he-0118
  text: "Is Liam's bedroom door closed? If it isn't, close it, but don't wake him."
  tasks:
    - "check_state Is c | theme=Liam's bedroom door | state=closed"
    - "check_state is c | theme=it->Liam's bedroom door"
    - "closing close dn | theme=it->Liam's bedroom door"
- id: he-0119
  text: "If the kitchen window is open, close it, and if the heater is off, switch it on."
  tasks:
    - "check_state is c | theme=the kitchen window | state=open"
    - "closing close dp | theme=it->the kitchen window"
    - "check_state is c | theme=the heater | state=off"
    - "switching switch dp | theme=it->the heater | state=on"
- id: he-0120
  text: "If you find my blue scarf, bring it to me. If my gloves are in the car, bring those too."
  tasks:
    - "searching find c | theme=my blue scarf"
    - "bringing bring dp | theme=it->my blue scarf | beneficiary=to me"
    - "check_state are c | theme=my gloves | location=in the car"
    - "bringing bring dp | theme=those->my gloves"
- id: he-0121
  text: "If the dishwasher is full, start it. If it's empty, put the dirty plates from the sink into the dishwasher."
  tasks:
    - "check_state is c | theme=the dishwasher | state=full"
    - "switching start dp | theme=it->the dishwasher"
    - "check_state 's c | theme=it->the dishwasher | state=empty"
    - "placing put dp | theme=the dirty plates | source=from the sink | goal=into the dishwasher"
  note: "two conditions on the same dishwasher with different states: they do not merge"
- id: he-0122
  text: "If the living room lamp is on, turn it off, and if you find my book on the sofa, bring it upstairs."
  tasks:
    - "check_state is c | theme=the living room lamp | state=on"
    - "switching turn dp | theme=it->the living room lamp | state=off"
    - "searching find c | theme=my book | location=on the sofa"
    - "bringing bring dp | theme=it->my book | goal=upstairs"
- id: he-0123
  text: "If the bathroom light is on, switch it off. If the door to the basement is open, shut it as well."
  tasks:
    - "check_state is c | theme=the bathroom light | state=on"
    - "switching switch dp | theme=it->the bathroom light | state=off"
    - "check_state is c | theme=the door to the basement | state=open"
    - "closing shut dp | theme=it->the door to the basement"
- id: he-0124
  text: "Go get me the charger from the office."
  tasks:
    - "motion Go s"
    - "bringing get s | beneficiary=me | theme=the charger | source=from the office"
- id: he-0125
  text: "Could you please go find Chloe's teddy bear? she can't sleep without it"
  tasks:
    - "motion go s"
    - "searching find s | theme=Chloe's teddy bear"
- id: he-0126
  text: "Put the milk back in the fridge and close the door properly"
  tasks:
    - "placing Put s | theme=the milk | goal=in the fridge"
    - "closing close s | theme=the door"
- id: he-0127
  text: "Turn the TV on, then hand me the remote."
  tasks:
    - "switching Turn s | theme=the TV | state=on"
    - "bringing hand s | beneficiary=me | theme=the remote"
- id: he-0128
  text: "Can you switch on the oven, take the chicken out of the fridge, and put it on the counter?"
  tasks:
    - "switching switch s | state=on | theme=the oven"
    - "taking take s | theme=the chicken | source=out of the fridge"
    - "placing put s | theme=it->the chicken | goal=on the counter"
- id: he-0129
  text: "Open the garage, grab the bike pump, and bring it to Leo."
  tasks:
    - "opening Open s | theme=the garage"
    - "taking grab s | theme=the bike pump"
    - "bringing bring s | theme=it->the bike pump | beneficiary=to Leo"
- id: he-0130
  text: "After you close the front door, turn on the alarm"
  tasks:
    - "closing close s | theme=the front door"
    - "switching turn s | state=on | theme=the alarm"
- id: he-0131
  text: "turn off the stereo in the living room, and if the kids are asleep, shut their door"
  tasks:
    - "switching turn s | state=off | theme=the stereo | location=in the living room"
    - "check_state are c | theme=the kids | state=asleep"
    - "closing shut dp | theme=their door"
- id: he-0132
  text: "Please bring the laundry basket upstairs and then come back down to the living room."
  tasks:
    - "bringing bring s | theme=the laundry basket | goal=upstairs"
    - "motion come s | goal=to the living room"
- id: he-0133
  text: "move to the hallway, turn right, and open the second door"
  tasks:
    - "motion move s | goal=to the hallway"
    - "motion turn s | direction=right"
    - "opening open s | theme=the second door"
- id: he-0134
  text: "Could you find the thermometer and give it to Sophie? She's in the bedroom."
  tasks:
    - "searching find s | theme=the thermometer"
    - "bringing give s | theme=it->the thermometer | beneficiary=to Sophie"
  note: "'She's in the bedroom' is context (a plain statement, not hedged): no task"
- id: he-0135
  text: "Take the recycling out to the bins by the garage and then shut the side gate."
  tasks:
    - "bringing Take s | theme=the recycling | goal=to the bins by the garage"
    - "closing shut s | theme=the side gate"
  note: "'take X out to PLACE' carries X there: bringing"
- id: he-0136
  text: "Fetch my phone if it's in the kitchen; otherwise look for it in the bedroom."
  tasks:
    - "bringing Fetch dp | theme=my phone"
    - "check_state 's c | theme=it->my phone | location=in the kitchen"
    - "searching look dn | theme=it->my phone | location=in the bedroom"
- id: he-0137
  text: "if the soup is cold put it in the microwave and turn the microwave on"
  tasks:
    - "check_state is c | theme=the soup | state=cold"
    - "placing put dp | theme=it->the soup | goal=in the microwave"
    - "switching turn dp | theme=the microwave | state=on"
- id: he-0138
  text: "Open the window unless the air conditioner is on."
  tasks:
    - "opening Open dn | theme=the window"
    - "check_state is c | theme=the air conditioner | state=on"
- id: he-0139
  text: "i think the remote is under the couch. can u get it for me"
  tasks:
    - "check_state is c | theme=the remote | location=under the couch"
    - "bringing get dp | theme=it->the remote | beneficiary=for me"
  note: "hedged statement with the request after it read as its positive branch"
- id: he-0140
  text: "If there isn't any toilet paper in the downstairs bathroom, take a roll from the hall cupboard and put it there."
  tasks:
    - "check_state is c | theme=any toilet paper | location=in the downstairs bathroom"
    - "taking take dn | theme=a roll | source=from the hall cupboard"
    - "placing put dn | theme=it->a roll | goal=there->in the downstairs bathroom"
- id: he-0141
  text: "Please check if the freezer door is shut, and close it if it isn't"
  tasks:
    - "check_state check c | theme=the freezer door | state=shut"
    - "closing close dn | theme=it->the freezer door"
    - "check_state is c | theme=it->the freezer door"
- id: he-0142
  text: "Find the TV remote and bring it to me; if you can't, turn the TV off."
  tasks:
    - "searching Find c | theme=the TV remote"
    - "bringing bring dp | theme=it->the TV remote | beneficiary=to me"
    - "switching turn dn | theme=the TV | state=off"
- id: he-0143
  text: "Mom's coming over at six. Can you open the front door for her, and turn on the porch light if it's off?"
  tasks:
    - "opening open s | theme=the front door | beneficiary=for her"
    - "switching turn dp | state=on | theme=the porch light"
    - "check_state 's c | theme=it->the porch light | state=off"
  note: "the condition covers only the last task; the first sentence is context"
- id: he-0144
  text: "Take the roast out of the oven when it's done, and switch the oven off."
  tasks:
    - "taking Take dp | theme=the roast | source=out of the oven"
    - "check_state 's c | theme=it->the roast | state=done"
    - "switching switch dp | theme=the oven | state=off"
  note: "'when it's done' is a condition; ', and' continues the branch (the oven goes off once the roast is out)"
- id: he-0145
  text: "could you go to the basement and see if the freezer is still running"
  tasks:
    - "motion go s | goal=to the basement"
    - "check_state see s | theme=the freezer | state=running"
  note: "a check with no dependent task: sequential (nothing depends on its outcome; the person wants to be told)"
- id: he-0146
  text: "I spilled juice on the floor. Bring me the paper towels from the kitchen, please."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the paper towels | source=from the kitchen"
- id: he-0147
  text: "Pick up the cushions from the floor and put them back on the sofa, then turn off the lamp."
  tasks:
    - "taking Pick s | theme=the cushions | source=from the floor"
    - "placing put s | theme=them->the cushions | goal=on the sofa"
    - "switching turn s | state=off | theme=the lamp"
- id: he-0148
  text: "If Noah's bedroom window is open and the heater is on, close the window."
  tasks:
    - "check_state is c | theme=Noah's bedroom window | state=open"
    - "check_state is c | theme=the heater | state=on"
    - "closing close dp | theme=the window"
  note: "a conjunction of two conditions: the graph rules can only hang the close under the nearer one (the heater), so the gold graph does not express 'both'; the labels are what the conventions give"
- id: he-0149
  text: "search the car for my sunglasses and if they're not there check the hallway table"
  tasks:
    - "searching search s | location=the car | theme=my sunglasses"
    - "check_state 're c | theme=they->my sunglasses | location=there->the car"
    - "searching check dn | location=the hallway table"
  note: "open case: 'if they're not there' after a search is a copula condition (check_state), which cannot merge into the search (different type); a person means 'if you don't find them'. Annotated as check_state conditional, the search sequential"
- id: he-0150
  text: "Hi! When you get a sec, could you bring me my headphones? They should be on my desk upstairs."
  tasks:
    - "bringing bring dp | beneficiary=me | theme=my headphones"
    - "check_state be c | theme=They->my headphones | location=on my desk upstairs"
  note: "open case: a hedged statement after the request is a hint where to look; per the hedged-statement convention it is a conditional and the bring its positive dependent (the nearest following conditional)"
