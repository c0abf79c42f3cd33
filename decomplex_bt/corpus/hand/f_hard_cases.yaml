# Hand-written corpus F, the hard cases of issue 16: an implicit negative after a
# plain command ("if that fails", "if you can't": the command is the conditional),
# "try to X, otherwise Y", a later condition that turns an earlier request into its
# else-branch ("instead", "just"), "X if C, or Y if not", the end of a branch
# ("either way", "in any case", "whatever happens", "afterwards", "then,
# regardless": what follows is sequential), restated conditions that merge across
# sentences, and narrative context before a request (no task in the context).
# New sentences in several rooms and household chores; none is a sample of the issue.
# Markup: see decomplex_bt/corpus/README.md and docs/annotation.md.
- id: hf-0001
  text: "Turn on the heater in the study. If it doesn't come on, bring me a blanket."
  tasks:
    - "switching Turn c | state=on | theme=the heater | location=in the study"
    - "bringing bring dn | beneficiary=me | theme=a blanket"
  note: "implicit negative: the failure clause carries no task"
- id: hf-0002
  text: "Open the shed door. If you can't, get the spare key from the kitchen drawer."
  tasks:
    - "opening Open c | theme=the shed door"
    - "bringing get dn | theme=the spare key | source=from the kitchen drawer"
- id: hf-0003
  text: "Switch the printer on, and if that fails, bring my laptop to the desk."
  tasks:
    - "switching Switch c | theme=the printer | state=on"
    - "bringing bring dn | theme=my laptop | goal=to the desk"
- id: hf-0004
  text: "Try to close the skylight; otherwise close the curtains in the attic."
  tasks:
    - "closing close c | theme=the skylight"
    - "closing close dn | theme=the curtains | location=in the attic"
- id: hf-0005
  text: "Start the dryer. If it won't run, hang the wet shirts on the balcony rail."
  tasks:
    - "switching Start c | theme=the dryer"
    - "placing hang dn | theme=the wet shirts | goal=on the balcony rail"
- id: hf-0006
  text: "Please fetch the ladder from the garage. If you cannot manage that, bring me the step stool instead."
  tasks:
    - "bringing fetch c | theme=the ladder | source=from the garage"
    - "bringing bring dn | beneficiary=me | theme=the step stool"
- id: hf-0007
  text: "Pick up the cat's bowl from the porch. Failing that, put some water in the blue dish."
  tasks:
    - "taking Pick c | theme=the cat's bowl | source=from the porch"
    - "placing put dn | theme=some water | goal=in the blue dish"
- id: hf-0008
  text: "Go to the cellar and switch on the freezer. If that doesn't work, come back to the kitchen."
  tasks:
    - "motion Go s | goal=to the cellar"
    - "switching switch c | state=on | theme=the freezer"
    - "motion come dn | goal=to the kitchen"
  note: "the failure clause is about the last request only"
- id: hf-0009
  text: "Try and open the jar of pickles, otherwise hand it to Ben."
  tasks:
    - "opening open c | theme=the jar of pickles"
    - "bringing hand dn | theme=it->the jar of pickles | beneficiary=to Ben"
- id: hf-0010
  text: "Put the casserole in the oven. If it doesn't fit, leave it on the stove top."
  tasks:
    - "placing Put c | theme=the casserole | goal=in the oven"
    - "placing leave dn | theme=it->the casserole | goal=on the stove top"
- id: hf-0011
  text: "Turn the fan off in the nursery; if you can't, open the nursery window."
  tasks:
    - "switching Turn c | theme=the fan | state=off | location=in the nursery"
    - "opening open dn | theme=the nursery window"
- id: hf-0012
  text: "Fetch the umbrella from the car. If that is not possible, bring me my raincoat."
  tasks:
    - "bringing Fetch c | theme=the umbrella | source=from the car"
    - "bringing bring dn | beneficiary=me | theme=my raincoat"
- id: hf-0013
  text: "Try to switch on the porch lamp, otherwise open the front curtains so I can see the path."
  tasks:
    - "switching switch c | state=on | theme=the porch lamp"
    - "opening open dn | theme=the front curtains"
  note: "'so I can see' gives a reason: no task"
- id: hf-0014
  text: "try to switch off the router otherwise bring me my phone"
  tasks:
    - "switching switch c | state=off | theme=the router"
    - "bringing bring dn | beneficiary=me | theme=my phone"
- id: hf-0015
  text: "Try to take the kite out of the tree, otherwise bring me the long broom."
  tasks:
    - "taking take c | theme=the kite | source=out of the tree"
    - "bringing bring dn | beneficiary=me | theme=the long broom"
- id: hf-0016
  text: "Please try to open the pickle jar. Otherwise, put it in the fridge."
  tasks:
    - "opening open c | theme=the pickle jar"
    - "placing put dn | theme=it->the pickle jar | goal=in the fridge"
- id: hf-0017
  text: "Try to find the fan's remote; otherwise just open the patio door."
  tasks:
    - "searching find c | theme=the fan's remote"
    - "opening open dn | theme=the patio door"
- id: hf-0018
  text: "Could you try to close the sunroof of the car? If that doesn't work, put a towel on the front seat."
  tasks:
    - "closing close c | theme=the sunroof of the car"
    - "placing put dn | theme=a towel | goal=on the front seat"
- id: hf-0019
  text: "Put the plates on the dining table, but if the table is dirty, leave them on the counter instead."
  tasks:
    - "placing Put dn | theme=the plates | goal=on the dining table"
    - "check_state is c | theme=the table | state=dirty"
    - "placing leave dp | theme=them->the plates | goal=on the counter"
  note: "'instead': the first request is the else-branch of the later condition"
- id: hf-0020
  text: "Switch the radio on in the kitchen. If the baby is asleep, just bring me the headphones instead."
  tasks:
    - "switching Switch dn | theme=the radio | state=on | location=in the kitchen"
    - "check_state is c | theme=the baby | state=asleep"
    - "bringing bring dp | beneficiary=me | theme=the headphones"
- id: hf-0021
  text: "Hang the towels on the line outside; if the line is wet, put them over the radiator instead."
  tasks:
    - "placing Hang dn | theme=the towels | goal=on the line outside"
    - "check_state is c | theme=the line | state=wet"
    - "placing put dp | theme=them->the towels | goal=over the radiator"
- id: hf-0022
  text: "Bring the kids their raincoats, but if the sun is out, bring them their caps instead."
  tasks:
    - "bringing Bring dn | beneficiary=the kids | theme=their raincoats"
    - "check_state is c | theme=the sun | state=out"
    - "bringing bring dp | beneficiary=them->the kids | theme=their caps"
- id: hf-0023
  text: "Leave the parcel at the front door. If the neighbour is in the garden, hand it to her instead."
  tasks:
    - "placing Leave dn | theme=the parcel | goal=at the front door"
    - "check_state is c | theme=the neighbour | location=in the garden"
    - "bringing hand dp | theme=it->the parcel | beneficiary=to her"
- id: hf-0024
  text: "Open the balcony door for the cat. If the heating is on, just open the small window."
  tasks:
    - "opening Open dn | theme=the balcony door | beneficiary=for the cat"
    - "check_state is c | theme=the heating | state=on"
    - "opening open dp | theme=the small window"
  note: "'just' marks the alternative as the earlier request's replacement"
- id: hf-0025
  text: "Put the milk in the fridge door, but if the door shelf is full, put it on the bottom shelf."
  tasks:
    - "placing Put dn | theme=the milk | goal=in the fridge door"
    - "check_state is c | theme=the door shelf | state=full"
    - "placing put dp | theme=it->the milk | goal=on the bottom shelf"
- id: hf-0026
  text: "Bring my reading glasses from the bedroom. If they are not on the nightstand, just bring the magnifier instead."
  tasks:
    - "bringing Bring dp | theme=my reading glasses | source=from the bedroom"
    - "check_state are c | theme=they->my reading glasses | location=on the nightstand"
    - "bringing bring dn | theme=the magnifier"
  note: "a negated later condition: the alternative is the negative branch, the first request the positive one"
- id: hf-0027
  text: "Take the dog's lead off the hook. If the dog is asleep, take the cat brush instead."
  tasks:
    - "taking Take dn | theme=the dog's lead | source=off the hook"
    - "check_state is c | theme=the dog | state=asleep"
    - "taking take dp | theme=the cat brush"
- id: hf-0028
  text: "Switch the lamp off if the baby is asleep, or close the curtains if she isn't."
  tasks:
    - "switching Switch dp | theme=the lamp | state=off"
    - "check_state is c | theme=the baby | state=asleep"
    - "closing close dn | theme=the curtains"
    - "check_state is c | theme=she->the baby"
  note: "'or ... if she isn't': the second request is the negative branch; the restatement merges"
- id: hf-0029
  text: "Take the laundry out of the washer if it is done, or switch the washer on if it is not."
  tasks:
    - "taking Take dp | theme=the laundry | source=out of the washer"
    - "check_state is c | theme=it->the laundry | state=done"
    - "switching switch dn | theme=the washer | state=on"
    - "check_state is c | theme=it->the laundry"
- id: hf-0030
  text: "Carry the plants onto the terrace if the sun is out, or leave them by the window if it isn't."
  tasks:
    - "bringing Carry dp | theme=the plants | goal=onto the terrace"
    - "check_state is c | theme=the sun | state=out"
    - "placing leave dn | theme=them->the plants | goal=by the window"
    - "check_state is c | theme=it->the sun"
- id: hf-0031
  text: "Fetch me the sugar if there is some in the cupboard, or bring the honey if not."
  tasks:
    - "bringing Fetch dp | beneficiary=me | theme=the sugar"
    - "check_state is c | theme=some->the sugar | location=in the cupboard"
    - "bringing bring dn | theme=the honey"
- id: hf-0032
  text: "Turn the boiler on if the house is cold, or else open the windows a bit if it is not."
  tasks:
    - "switching Turn dp | theme=the boiler | state=on"
    - "check_state is c | theme=the house | state=cold"
    - "opening open dn | theme=the windows"
    - "check_state is c | theme=it->the house"
- id: hf-0033
  text: "If the bird cage is open, close it, otherwise give the bird some fresh water. Whatever happens, switch off the hall light afterwards."
  tasks:
    - "check_state is c | theme=the bird cage | state=open"
    - "closing close dp | theme=it->the bird cage"
    - "bringing give dn | beneficiary=the bird | theme=some fresh water"
    - "switching switch s | state=off | theme=the hall light"
  note: "'whatever happens' ends the branch"
- id: hf-0034
  text: "Look in the tool box for the tape measure, and if you find it, bring it to the garage. Then, regardless, close the tool box."
  tasks:
    - "searching Look c | location=in the tool box | theme=the tape measure"
    - "searching find c | theme=it->the tape measure"
    - "bringing bring dp | theme=it->the tape measure | goal=to the garage"
    - "closing close s | theme=the tool box"
- id: hf-0035
  text: "Check if the coffee machine is on; if so, turn it off, and either way bring me a glass of water."
  tasks:
    - "check_state Check c | theme=the coffee machine | state=on"
    - "switching turn dp | theme=it->the coffee machine | state=off"
    - "bringing bring s | beneficiary=me | theme=a glass of water"
- id: hf-0036
  text: "Try to find my wallet in the car. If you can't, look under the sofa. Afterwards, come to the study."
  tasks:
    - "searching find c | theme=my wallet | location=in the car"
    - "searching look dn | location=under the sofa"
    - "motion come s | goal=to the study"
- id: hf-0037
  text: "If the kettle is empty, bring it to the sink, otherwise turn it on. No matter what, put two cups on the tray."
  tasks:
    - "check_state is c | theme=the kettle | state=empty"
    - "bringing bring dp | theme=it->the kettle | goal=to the sink"
    - "switching turn dn | theme=it->the kettle | state=on"
    - "placing put s | theme=two cups | goal=on the tray"
- id: hf-0038
  text: "Is the car window open? If it is, close it. Either way, bring the car keys back to the hook."
  tasks:
    - "check_state Is c | theme=the car window | state=open"
    - "check_state is c | theme=it->the car window"
    - "closing close dp | theme=it->the car window"
    - "bringing bring s | theme=the car keys | goal=to the hook"
- id: hf-0039
  text: "Search the laundry basket for my blue sock, and if you can't find it, search the dryer. Then, in any case, carry the basket to the bedroom."
  tasks:
    - "searching Search c | location=the laundry basket | theme=my blue sock"
    - "searching find c | theme=it->my blue sock"
    - "searching search dn | location=the dryer"
    - "bringing carry s | theme=the basket | goal=to the bedroom"
- id: hf-0040
  text: "Go to the porch and see if the parcel is on the bench; if it is, bring it inside. Whatever happens, shut the front door behind you."
  tasks:
    - "motion Go s | goal=to the porch"
    - "check_state see c | theme=the parcel | location=on the bench"
    - "check_state is@2 c | theme=it->the parcel"
    - "bringing bring dp | theme=it->the parcel | goal=inside"
    - "closing shut s | theme=the front door"
- id: hf-0041
  text: "If Ben is awake, take him his milk, and if he isn't, leave the milk on his dresser. Either way, switch off the landing light."
  tasks:
    - "check_state is c | theme=Ben | state=awake"
    - "bringing take dp | beneficiary=him->Ben | theme=his milk"
    - "check_state is c | theme=he->Ben"
    - "placing leave dn | theme=the milk | goal=on his dresser"
    - "switching switch s | state=off | theme=the landing light"
- id: hf-0042
  text: "If the hose is in the shed, bring it to the garden, otherwise look for it in the garage, and close the shed either way."
  tasks:
    - "check_state is c | theme=the hose | location=in the shed"
    - "bringing bring dp | theme=it->the hose | goal=to the garden"
    - "searching look dn | theme=it->the hose | location=in the garage"
    - "closing close s | theme=the shed"
  note: "'either way' after the task frees it from the branch"
- id: hf-0043
  text: "There might be some bread in the bread bin. If there is, put two slices on a plate for me."
  tasks:
    - "check_state be c | theme=some bread | location=in the bread bin"
    - "check_state is c"
    - "placing put dp | theme=two slices | goal=on a plate | beneficiary=for me"
  note: "the hedge is the condition; 'if there is' restates it and merges"
- id: hf-0044
  text: "Check whether the garage light is still on. If it is not, come back to me. If it is, switch it off."
  tasks:
    - "check_state Check c | theme=the garage light | state=on"
    - "check_state is@2 c | theme=it->the garage light"
    - "motion come dn | goal=to me"
    - "check_state is c | theme=it->the garage light"
    - "switching switch dp | theme=it->the garage light | state=off"
- id: hf-0045
  text: "Search the cupboard under the stairs for the torch. When you find it, put it by the front door. If you can't find it there, bring me some candles."
  tasks:
    - "searching Search c | location=the cupboard under the stairs | theme=the torch"
    - "searching find c | theme=it->the torch"
    - "placing put dp | theme=it->the torch | goal=by the front door"
    - "searching find c | theme=it->the torch | location=there->the cupboard under the stairs"
    - "bringing bring dn | beneficiary=me | theme=some candles"
- id: hf-0046
  text: "I think there could be some ice in the freezer. If there isn't any, bring me cold water from the fridge; if there is, put some in my glass."
  tasks:
    - "check_state be c | theme=some ice | location=in the freezer"
    - "check_state is c"
    - "bringing bring dn | beneficiary=me | theme=cold water | source=from the fridge"
    - "check_state is c"
    - "placing put dp | theme=some->some ice | goal=in my glass"
- id: hf-0047
  text: "See if the garden gate is locked. If it isn't, close it properly."
  tasks:
    - "check_state See c | theme=the garden gate | state=locked"
    - "check_state is@2 c | theme=it->the garden gate"
    - "closing close dn | theme=it->the garden gate"
- id: hf-0048
  text: "Maybe the remote is under a cushion. If it is there, hand it to grandpa; if it's not, look on the bookshelf."
  tasks:
    - "check_state is c | theme=the remote | location=under a cushion"
    - "check_state is c | theme=it->the remote | location=there->under a cushion"
    - "bringing hand dp | theme=it->the remote | beneficiary=to grandpa"
    - "check_state 's c | theme=it->the remote"
    - "searching look dn | location=on the bookshelf"
- id: hf-0049
  text: "Verify that the fridge door is shut. If it isn't, shut it. If it is, just bring me the butter."
  tasks:
    - "check_state Verify c | theme=the fridge door | state=shut"
    - "check_state is@2 c | theme=it->the fridge door"
    - "closing shut dn | theme=it->the fridge door"
    - "check_state is c | theme=it->the fridge door"
    - "bringing bring dp | beneficiary=me | theme=the butter"
- id: hf-0050
  text: "The delivery man left the gate open. Shut it, would you?"
  tasks:
    - "closing Shut s | theme=it"
  note: "narrative context: no task; one closing"
- id: hf-0051
  text: "Somebody turned the music up really loud. Switch it off, please."
  tasks:
    - "switching Switch s | theme=it | state=off"
- id: hf-0052
  text: "The kids scattered their crayons all over the rug. Pick them up and put them in the box."
  tasks:
    - "taking Pick s | theme=them"
    - "placing put s | theme=them | goal=in the box"
- id: hf-0053
  text: "Grandma dropped her glasses behind the armchair. Could you get them for her?"
  tasks:
    - "bringing get s | theme=them | beneficiary=for her"
- id: hf-0054
  text: "My phone is on the desk upstairs and the battery is nearly flat. Bring it down to me."
  tasks:
    - "bringing Bring s | theme=it | beneficiary=to me"
  note: "plain statements are context, not conditions"
- id: hf-0055
  text: "Dad forgot to switch off the garage light again. Turn it off, please."
  tasks:
    - "switching Turn s | theme=it | state=off"
  note: "what someone forgot to do is context: the 'switch' there is no task"
- id: hf-0056
  text: "Our guests left their coats on the sofa. Hang them in the hall closet."
  tasks:
    - "placing Hang s | theme=them | goal=in the hall closet"
- id: hf-0057
  text: "I spilled some juice near the fridge. Bring me a towel from the bathroom."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=a towel | source=from the bathroom"
- id: hf-0058
  text: "The printer has been on since yesterday. Could you switch it off?"
  tasks:
    - "switching switch s | theme=it | state=off"
- id: hf-0059
  text: "Lucy left the bathroom tap running. Close it, please."
  tasks:
    - "closing Close s | theme=it"
- id: hf-0060
  text: "The cat knocked my keys off the shelf. Pick them up and hand them to me."
  tasks:
    - "taking Pick s | theme=them"
    - "bringing hand s | theme=them | beneficiary=to me"
