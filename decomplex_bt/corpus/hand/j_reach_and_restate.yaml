# Hand-written corpus J: how far a condition reaches and how a condition is said again
# (issue 16), as people talk to a home robot (lower case, no punctuation, typos,
# fillers, run-ons), in new rooms, objects and wordings:
# - the reach of an "if": a condition governs the clause(s) it governs; "if X, do A and
#   B" keeps B under X, while a task after "and also", "after that", "then", a
#   "because ..." reason or a new sentence is back at the top level;
# - "then" / "and then" after a branch (after an else branch, after a dependent) ends
#   it, while "if X then A and B" opens it;
# - restated conditions in other words, also with the opposite state ("check whether
#   the door is locked. if it's unlocked, lock it"): the restatement names no state of
#   its own, as "if it is not", it merges into the first test, and its dependents take
#   the polarity of what they mean (an opposite state is the negative branch);
# - narrative context with no task, and hedged statements that are conditions;
# - implicit negatives across sentences after a plain command, and "try X, otherwise
#   Y" in new wordings.
# Markup: see decomplex_bt/corpus/README.md and docs/annotation.md.
- id: hj-0001
  text: "if the porch light is on turn it off and lock the front door"
  tasks:
    - "check_state is c | theme=the porch light | state=on"
    - "switching turn dp | theme=it->the porch light | state=off"
    - "closing lock dp | theme=the front door"
  note: "both tasks joined by 'and' are under the condition"
- id: hj-0002
  text: "if the porch light is on turn it off. and lock the front door while youre out there"
  tasks:
    - "check_state is c | theme=the porch light | state=on"
    - "switching turn dp | theme=it->the porch light | state=off"
    - "closing lock s | theme=the front door"
  note: "a new sentence: the lock is back at the top level"
- id: hj-0003
  text: "if the garage door is up close it and also switch off the light in there"
  tasks:
    - "check_state is c | theme=the garage door | state=up"
    - "closing close dp | theme=it->the garage door"
    - "switching switch s | state=off | theme=the light | location=in there"
  note: "'and also' starts another request outside the branch"
- id: hj-0004
  text: "If the bins are full, wheel them down to the kerb, after that bring the recycling box back in."
  tasks:
    - "check_state are c | theme=the bins | state=full"
    - "bringing wheel dp | theme=them->the bins | goal=to the kerb"
    - "bringing bring s | theme=the recycling box | goal=in"
- id: hj-0005
  text: "if the baby's asleep shut the nursery door because im going to hoover, then bring the hoover down from the landing"
  tasks:
    - "check_state 's c | theme=the baby | state=asleep"
    - "closing shut dp | theme=the nursery door"
    - "bringing bring s | theme=the hoover | goal=down | source=from the landing"
  note: "the reason ends the clause; 'then' starts a new request"
- id: hj-0006
  text: "If the kettle has boiled, switch it off. Then carry two mugs through to the lounge."
  tasks:
    - "check_state boiled c | theme=the kettle"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "bringing carry s | theme=two mugs | goal=to the lounge"
- id: hj-0007
  text: "if the dog's bowl is empty put it by the sink and get the dog food out of the pantry"
  tasks:
    - "check_state is c | theme=the dog's bowl | state=empty"
    - "placing put dp | theme=it->the dog's bowl | goal=by the sink"
    - "taking get dp | theme=the dog food | source=out of the pantry"
- id: hj-0008
  text: "if the dog's bowl is empty put it by the sink. also grab the lead off the hook"
  tasks:
    - "check_state is c | theme=the dog's bowl | state=empty"
    - "placing put dp | theme=it->the dog's bowl | goal=by the sink"
    - "taking grab s | theme=the lead | source=off the hook"
  note: "a new sentence with 'also' is another request"
- id: hj-0009
  text: "If the washing's dry, bring it in and put it on our bed, and then close the back door."
  tasks:
    - "check_state 's c | theme=the washing | state=dry"
    - "bringing bring dp | theme=it->the washing | goal=in"
    - "placing put dp | theme=it->the washing | goal=on our bed"
    - "closing close s | theme=the back door"
- id: hj-0010
  text: "if the heating is off switch it on because its freezing in here and also draw the lounge curtains"
  tasks:
    - "check_state is c | theme=the heating | state=off"
    - "switching switch dp | theme=it->the heating | state=on"
    - "closing draw s | theme=the lounge curtains"
- id: hj-0011
  text: "if there's post on the mat bring it to me, then go and check the side gate"
  tasks:
    - "check_state 's c | theme=post | location=on the mat"
    - "bringing bring dp | theme=it->post | beneficiary=to me"
    - "motion go s"
    - "check_state check s | theme=the side gate"
- id: hj-0012
  text: "once the dryer stops pull the towels out and hang them on the rail in the bathroom"
  tasks:
    - "check_state stops c | theme=the dryer"
    - "taking pull dp | theme=the towels"
    - "placing hang dp | theme=them->the towels | goal=on the rail in the bathroom"
- id: hj-0013
  text: "when the dryer beeps take the towels out. after that head back to your dock"
  tasks:
    - "check_state beeps c | theme=the dryer"
    - "taking take dp | theme=the towels"
    - "motion head s | goal=to your dock"
- id: hj-0014
  text: "if grandad is out in the garden take him his sun hat"
  tasks:
    - "check_state is c | theme=grandad | location=in the garden"
    - "bringing take dp | beneficiary=him->grandad | theme=his sun hat"
- id: hj-0015
  text: "If the printer tray is empty, get a pack of paper from the cupboard and put it in the tray. Afterwards switch off the desk lamp."
  tasks:
    - "check_state is c | theme=the printer tray | state=empty"
    - "taking get dp | theme=a pack of paper | source=from the cupboard"
    - "placing put dp | theme=it->a pack of paper | goal=in the tray"
    - "switching switch s | state=off | theme=the desk lamp"
- id: hj-0016
  text: "if it starts raining bring the cushions in from the patio and shut the patio doors"
  tasks:
    - "check_state starts c | theme=it | state=raining"
    - "bringing bring dp | theme=the cushions | goal=in | source=from the patio"
    - "closing shut dp | theme=the patio doors"
- id: hj-0017
  text: "if it starts raining bring the cushions in off the patio. Also could you open the skylight in the hall"
  tasks:
    - "check_state starts c | theme=it | state=raining"
    - "bringing bring dp | theme=the cushions | goal=in | source=off the patio"
    - "opening open s | theme=the skylight | location=in the hall"
- id: hj-0018
  text: "if the front room's cold, put the heater on and close the door behind you, then come back here"
  tasks:
    - "check_state 's c | theme=the front room | state=cold"
    - "switching put dp | theme=the heater | state=on"
    - "closing close dp | theme=the door"
    - "motion come s | goal=here"
- id: hj-0019
  text: "if someone's at the door open it and take the parcel off them. im on a call so dont let them in"
  tasks:
    - "check_state 's c | theme=someone | location=at the door"
    - "opening open dp | theme=it"
    - "taking take dp | theme=the parcel | source=off them"
  note: "the call is context and 'dont let them in' is a negated request: no task"
- id: hj-0020
  text: "if the dishwasher's done unload the mugs and hang them on the mug tree and after that switch the kitchen light off"
  tasks:
    - "check_state done c | theme=the dishwasher"
    - "taking unload dp | theme=the mugs"
    - "placing hang dp | theme=them->the mugs | goal=on the mug tree"
    - "switching switch s | theme=the kitchen light | state=off"
- id: hj-0021
  text: "if my phone's on the charger bring it up to me oh and also turn the landing light on"
  tasks:
    - "check_state 's c | theme=my phone | location=on the charger"
    - "bringing bring dp | theme=it->my phone | goal=up | beneficiary=to me"
    - "switching turn s | theme=the landing light | state=on"
- id: hj-0022
  text: "If the back door is unlocked, lock it. Then check the windows in the conservatory."
  tasks:
    - "check_state is c | theme=the back door | state=unlocked"
    - "closing lock dp | theme=it->the back door"
    - "check_state check s | theme=the windows | location=in the conservatory"
- id: hj-0023
  text: "if the shed's open close it and lock it then come back to the kitchen"
  tasks:
    - "check_state 's c | theme=the shed | state=open"
    - "closing close dp | theme=it->the shed"
    - "closing lock dp | theme=it->the shed"
    - "motion come s | goal=to the kitchen"
- id: hj-0024
  text: "If Maya's awake bring her the milk bottle from the fridge and switch on her night light. If not just close her door."
  tasks:
    - "check_state 's c | theme=Maya | state=awake"
    - "bringing bring dp | beneficiary=her->Maya | theme=the milk bottle | source=from the fridge"
    - "switching switch dp | state=on | theme=her night light"
    - "closing close dn | theme=her door"
- id: hj-0025
  text: "if the hall light is off flick it on and if the kids are asleep pull their door to"
  tasks:
    - "check_state is c | theme=the hall light | state=off"
    - "switching flick dp | theme=it->the hall light | state=on"
    - "check_state are c | theme=the kids | state=asleep"
    - "closing pull dp | theme=their door"
  note: "each condition governs only its own clause"
- id: hj-0026
  text: "if the coffee machine is still on turn it off because its been on all morning and also bring my mug back from the office"
  tasks:
    - "check_state is c | theme=the coffee machine | state=on"
    - "switching turn dp | theme=it->the coffee machine | state=off"
    - "bringing bring s | theme=my mug | source=from the office"
- id: hj-0027
  text: "switch the fan on if its stuffy in the study and open the window a crack"
  tasks:
    - "switching switch dp | theme=the fan | state=on"
    - "check_state its c | theme=the study | state=stuffy"
    - "opening open s | theme=the window"
  note: "'A if C and B': the condition closes A's clause, B is a new request"
- id: hj-0028
  text: "draw the study blinds and put the big lamp on if it's getting dark"
  tasks:
    - "closing draw dp | theme=the study blinds"
    - "switching put dp | theme=the big lamp | state=on"
    - "check_state getting c | theme=it | state=dark"
  note: "the writer means both under the trailing condition"
- id: hj-0029
  text: "bring the washing in if it's raining. also shut the skylight in the bathroom"
  tasks:
    - "bringing bring dp | theme=the washing | goal=in"
    - "check_state 's c | theme=it | state=raining"
    - "closing shut s | theme=the skylight | location=in the bathroom"
- id: hj-0030
  text: "robot if the greenhouse vents are shut open them, its going to be roasting today, and after that bring the watering can to the back step"
  tasks:
    - "check_state are c | theme=the greenhouse vents | state=shut"
    - "opening open dp | theme=them->the greenhouse vents"
    - "bringing bring s | theme=the watering can | goal=to the back step"
  note: "the weather remark is context"
- id: hj-0031
  text: "if the fish tank light is on turn it off and the pump too and then go recharge"
  tasks:
    - "check_state is c | theme=the fish tank light | state=on"
    - "switching turn dp | theme=it->the fish tank light | state=off"
    - "motion go s"
  note: "'and the pump too' is a coordinated theme of the same switching; recharging is no task of its own"
- id: hj-0032
  text: "if the towels in the downstairs loo are dirty take them to the washing machine and put clean ones out. because we have guests coming, also open the window in there"
  tasks:
    - "check_state are c | theme=the towels in the downstairs loo | state=dirty"
    - "bringing take dp | theme=them->the towels in the downstairs loo | goal=to the washing machine"
    - "placing put dp | theme=clean ones | goal=out"
    - "opening open s | theme=the window | location=in there"
- id: hj-0033
  text: "when ur done in the kitchen go up to the attic and if the window up there is open close it. then come down to the hall"
  tasks:
    - "motion go s | goal=to the attic"
    - "check_state is c | theme=the window up there | state=open"
    - "closing close dp | theme=it->the window up there"
    - "motion come s | goal=to the hall"
  note: "'when ur done in the kitchen' only says when"
- id: hj-0034
  text: "If the iron's still plugged in switch it off at the wall and put it on the windowsill to cool, then bring me the ironing basket"
  tasks:
    - "check_state plugged c | theme=the iron"
    - "switching switch dp | theme=it->the iron | state=off"
    - "placing put dp | theme=it->the iron | goal=on the windowsill"
    - "bringing bring s | beneficiary=me | theme=the ironing basket"
- id: hj-0035
  text: "if the chickens are out put them back in the run and close the gate, the fox was about last night"
  tasks:
    - "check_state are c | theme=the chickens | state=out"
    - "placing put dp | theme=them->the chickens | goal=in the run"
    - "closing close dp | theme=the gate"
  note: "the fox is context"
- id: hj-0036
  text: "if the chickens are out put them back in the run. The fox was about last night. Close the big gate too."
  tasks:
    - "check_state are c | theme=the chickens | state=out"
    - "placing put dp | theme=them->the chickens | goal=in the run"
    - "closing Close s | theme=the big gate"
- id: hj-0037
  text: "if the paddling pool is still out bring it into the garage and then switch on the porch light cause its getting dark"
  tasks:
    - "check_state is c | theme=the paddling pool | state=out"
    - "bringing bring dp | theme=it->the paddling pool | goal=into the garage"
    - "switching switch s | state=on | theme=the porch light"
- id: hj-0038
  text: "if the blinds in the office are down pull them up and switch the monitor on, I want to start work at nine"
  tasks:
    - "check_state are c | theme=the blinds in the office | state=down"
    - "opening pull dp | theme=them->the blinds in the office"
    - "switching switch dp | theme=the monitor | state=on"
- id: hj-0039
  text: "if the blinds in the office are down pull them up. I want to start at nine so switch the monitor on as well"
  tasks:
    - "check_state are c | theme=the blinds in the office | state=down"
    - "opening pull dp | theme=them->the blinds in the office"
    - "switching switch s | theme=the monitor | state=on"
- id: hj-0040
  text: "if the sofa cushions are on the floor put them back on the sofa and after that take the cups in the lounge to the sink"
  tasks:
    - "check_state are c | theme=the sofa cushions | location=on the floor"
    - "placing put dp | theme=them->the sofa cushions | goal=on the sofa"
    - "bringing take s | theme=the cups | source=in the lounge | goal=to the sink"
- id: hj-0041
  text: "if the oven's still on switch it off, otherwise leave it, and then come through to the study"
  tasks:
    - "check_state 's c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
    - "motion come s | goal=to the study"
  note: "'leave it' is no task; ', and then' ends the branch"
- id: hj-0042
  text: "check if the shed is locked. if it isn't, lock it; otherwise bring me the key. then go back to the kitchen"
  tasks:
    - "check_state check c | theme=the shed | state=locked"
    - "check_state is@2 c | theme=it->the shed"
    - "closing lock dn | theme=it->the shed"
    - "bringing bring dp | beneficiary=me | theme=the key"
    - "motion go s | goal=to the kitchen"
  note: "after the else branch, a new sentence with 'then' is back at the top level"
- id: hj-0043
  text: "if the light in the pantry is on turn it off then fetch me the flour"
  tasks:
    - "check_state is c | theme=the light in the pantry | state=on"
    - "switching turn dp | theme=it->the light in the pantry | state=off"
    - "bringing fetch s | beneficiary=me | theme=the flour"
  note: "'then' after the dependent ends the branch"
- id: hj-0044
  text: "if the light in the pantry is on then turn it off and fetch me the flour"
  tasks:
    - "check_state is c | theme=the light in the pantry | state=on"
    - "switching turn dp | theme=it->the light in the pantry | state=off"
    - "bringing fetch dp | beneficiary=me | theme=the flour"
  note: "'then' right after the condition opens the branch; 'and' continues it"
- id: hj-0045
  text: "if the car's in the drive then open the garage and bring the shopping in"
  tasks:
    - "check_state 's c | theme=the car | location=in the drive"
    - "opening open dp | theme=the garage"
    - "bringing bring dp | theme=the shopping | goal=in"
- id: hj-0046
  text: "unless the kids are home switch the heating off, then lock up"
  tasks:
    - "check_state are c | theme=the kids | state=home"
    - "switching switch dn | theme=the heating | state=off"
    - "closing lock s"
- id: hj-0047
  text: "If the tap in the utility room is dripping, turn it off properly. Otherwise leave it. Then check on the baby."
  tasks:
    - "check_state is c | theme=the tap in the utility room | state=dripping"
    - "switching turn dp | theme=it->the tap in the utility room | state=off"
    - "check_state check s | theme=the baby"
- id: hj-0048
  text: "if you find the claw hammer in the shed bring it in, otherwise look in the toolbox in the garage, and then put the picture frame on the dining table"
  tasks:
    - "searching find c | theme=the claw hammer | location=in the shed"
    - "bringing bring dp | theme=it->the claw hammer | goal=in"
    - "searching look dn | location=in the toolbox in the garage"
    - "placing put s | theme=the picture frame | goal=on the dining table"
- id: hj-0049
  text: "see if there's milk in the fridge, if there is bring me a glass, if there isn't bring me orange juice instead, then turn off the kitchen light"
  tasks:
    - "check_state see c | theme=milk | location=in the fridge"
    - "check_state is c"
    - "bringing bring dp | beneficiary=me | theme=a glass"
    - "check_state is c"
    - "bringing bring dn | beneficiary=me | theme=orange juice"
    - "switching turn s | theme=the kitchen light | state=off"
- id: hj-0050
  text: "if the guest room radiator is cold turn it up, if not turn it down a bit and then open the guest room window"
  tasks:
    - "check_state is c | theme=the guest room radiator | state=cold"
    - "switching turn dp | theme=it->the guest room radiator | state=up"
    - "switching turn dn | theme=it->the guest room radiator | state=down"
    - "opening open s | theme=the guest room window"
- id: hj-0051
  text: "if the cat is in the conservatory shut the door on her, otherwise look for her upstairs and put her in the conservatory and then switch the hall light off"
  tasks:
    - "check_state is c | theme=the cat | location=in the conservatory"
    - "closing shut dp | theme=the door"
    - "searching look dn | theme=her->the cat | location=upstairs"
    - "placing put dn | theme=her->the cat | goal=in the conservatory"
    - "switching switch s | theme=the hall light | state=off"
  note: "'and' continues the else branch, 'and then' ends it"
- id: hj-0052
  text: "bring me the umbrella if its raining then shut the front door behind you"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=the umbrella"
    - "check_state its c | state=raining"
    - "closing shut s | theme=the front door"
- id: hj-0053
  text: "If the post has come, put the letters on my desk; otherwise, wait by the door. Then go and charge."
  tasks:
    - "check_state come c | theme=the post"
    - "placing put dp | theme=the letters | goal=on my desk"
    - "motion go s"
  note: "waiting is no task type"
- id: hj-0054
  text: "if the side gate's open close it, if it's shut check the bolt is across and after that walk back to the patio"
  tasks:
    - "check_state 's c | theme=the side gate | state=open"
    - "closing close dp | theme=it->the side gate"
    - "check_state 's c | theme=it->the side gate"
    - "check_state check dn | theme=the bolt | state=across"
    - "motion walk s | goal=to the patio"
  note: "'shut' is the opposite of 'open': the restatement names no state of its own and its dependent is the negative branch"
- id: hj-0055
  text: "if the bath upstairs is overflowing turn the taps off and bring every towel you can find, then open the bathroom window"
  tasks:
    - "check_state is c | theme=the bath upstairs | state=overflowing"
    - "switching turn dp | theme=the taps | state=off"
    - "bringing bring dp | theme=every towel you can find"
    - "opening open s | theme=the bathroom window"
- id: hj-0056
  text: "check whether the back door is locked. if it's unlocked, lock it"
  tasks:
    - "check_state check c | theme=the back door | state=locked"
    - "check_state 's c | theme=it->the back door"
    - "closing lock dn | theme=it->the back door"
  note: "'unlocked' restates the test negated, as 'if it is not'; it merges"
- id: hj-0057
  text: "go see if the kettle is full. if its empty put it under the tap and switch it on"
  tasks:
    - "motion go s"
    - "check_state see c | theme=the kettle | state=full"
    - "check_state its c | theme=it->the kettle"
    - "placing put dn | theme=it->the kettle | goal=under the tap"
    - "switching switch dn | theme=it->the kettle | state=on"
  note: "'empty' is the opposite of 'full': the negative branch of the one test"
- id: hj-0058
  text: "can u check the garage door is shut, if its open close it and if its shut already just come back"
  tasks:
    - "check_state check c | theme=the garage door | state=shut"
    - "check_state its c | theme=it->the garage door"
    - "closing close dn | theme=it->the garage door"
    - "check_state its c | theme=it->the garage door"
    - "motion come dp"
  note: "'open' is the negative branch of 'shut'; 'shut already' restates it positively; both merge"
- id: hj-0059
  text: "see whether the hall heater is off. if it's still running, switch it off at the plug"
  tasks:
    - "check_state see c | theme=the hall heater | state=off"
    - "check_state 's c | theme=it->the hall heater"
    - "switching switch dn | theme=it->the hall heater | state=off"
- id: hj-0060
  text: "look in the fridge and see if the milk is still good. if it's gone off take it out and put it by the bin"
  tasks:
    - "searching look s | location=in the fridge"
    - "check_state see c | theme=the milk | state=good"
    - "check_state gone c | theme=it->the milk"
    - "taking take dn | theme=it->the milk"
    - "placing put dn | theme=it->the milk | goal=by the bin"
- id: hj-0061
  text: "Check the living room windows are closed. If any of them are open, shut them."
  tasks:
    - "check_state Check c | theme=the living room windows | state=closed"
    - "check_state are@2 c | theme=any of them->the living room windows"
    - "closing shut dn | theme=them->the living room windows"
- id: hj-0062
  text: "is the chest freezer lid down properly? if it's ajar shut it"
  tasks:
    - "check_state is c | theme=the chest freezer lid | state=down"
    - "check_state 's c | theme=it->the chest freezer lid"
    - "closing shut dn | theme=it->the chest freezer lid"
  note: "a question as the test; 'ajar' restates it negated"
- id: hj-0063
  text: "check if the porch light's on, and if it's off put it on for me"
  tasks:
    - "check_state check c | theme=the porch light | state=on"
    - "check_state 's@2 c | theme=it->the porch light"
    - "switching put dn | theme=it->the porch light | state=on"
- id: hj-0064
  text: "have a look whether the bathroom is free. if it's occupied come back to the hall, if it's empty put the clean towels on the rail"
  tasks:
    - "check_state look c | theme=the bathroom | state=free"
    - "check_state 's c | theme=it->the bathroom"
    - "motion come dn | goal=to the hall"
    - "check_state 's c | theme=it->the bathroom"
    - "placing put dp | theme=the clean towels | goal=on the rail"
  note: "'occupied' and 'empty' restate 'free' in other words: negative, then positive"
- id: hj-0065
  text: "Check the oven's off before we go out. If it's still on, turn it off. If it's already off, just lock the back door."
  tasks:
    - "check_state Check c | theme=the oven | state=off"
    - "check_state 's@2 c | theme=it->the oven"
    - "switching turn dn | theme=it->the oven | state=off"
    - "check_state 's c | theme=it->the oven"
    - "closing lock dp | theme=the back door"
  note: "'before we go out' only says when"
- id: hj-0066
  text: "see whether the garden tap is running. if it's turned off leave it, if it's on turn it off"
  tasks:
    - "check_state see c | theme=the garden tap | state=running"
    - "check_state 's c | theme=it->the garden tap"
    - "check_state 's c | theme=it->the garden tap"
    - "switching turn dp | theme=it->the garden tap | state=off"
  note: "'turned off' is the negative branch, with nothing to do; 'on' restates 'running'"
- id: hj-0067
  text: "go and see if the study window is closed, if it's wide open shut it and pull the blind down too"
  tasks:
    - "motion go s"
    - "check_state see c | theme=the study window | state=closed"
    - "check_state 's c | theme=it->the study window"
    - "closing shut dn | theme=it->the study window"
    - "closing pull dn | theme=the blind"
- id: hj-0068
  text: "find out if the kids are in bed. if they're still up send them, no, just bring me the baby monitor"
  tasks:
    - "check_state find c | theme=the kids | location=in bed"
    - "check_state 're c | theme=they->the kids"
    - "bringing bring dn | beneficiary=me | theme=the baby monitor"
  note: "'still up' is the opposite of 'in bed'; the self-correction keeps the bring"
- id: hj-0069
  text: "check whether the washing machine is empty. If there's still stuff in it take it out and hang it on the airer"
  tasks:
    - "check_state check c | theme=the washing machine | state=empty"
    - "check_state 's c | location=in it->the washing machine"
    - "taking take dn | theme=it"
    - "placing hang dn | theme=it | goal=on the airer"
  note: "'still stuff in it' says the machine is not empty"
- id: hj-0070
  text: "check the hob is cold. if it's still hot dont put anything on it, just bring the pan over to the table"
  tasks:
    - "check_state check c | theme=the hob | state=cold"
    - "check_state 's c | theme=it->the hob"
    - "bringing bring dn | theme=the pan | goal=to the table"
  note: "the negated request is no task"
- id: hj-0071
  text: "see if the back bedroom is tidy, if its a mess shut the door so the guests dont see it"
  tasks:
    - "check_state see c | theme=the back bedroom | state=tidy"
    - "check_state its c | theme=it->the back bedroom"
    - "closing shut dn | theme=the door"
- id: hj-0072
  text: "Check that the car is locked. If it's not, lock it. If it is, bring me the keys."
  tasks:
    - "check_state Check c | theme=the car | state=locked"
    - "check_state 's c | theme=it->the car"
    - "closing lock dn | theme=it->the car"
    - "check_state is c | theme=it->the car"
    - "bringing bring dp | beneficiary=me | theme=the keys"
- id: hj-0073
  text: "see if the rabbit's water bottle is full. if it's dry fetch the jug from the pantry"
  tasks:
    - "check_state see c | theme=the rabbit's water bottle | state=full"
    - "check_state 's@2 c | theme=it->the rabbit's water bottle"
    - "bringing fetch dn | theme=the jug | source=from the pantry"
  note: "'dry' restates 'full' negated"
- id: hj-0074
  text: "check whether there is any bread left. if there isn't any, bring me the crackers from the cupboard"
  tasks:
    - "check_state check c | theme=any bread"
    - "check_state is@2 c | theme=any->any bread"
    - "bringing bring dn | beneficiary=me | theme=the crackers | source=from the cupboard"
- id: hj-0075
  text: "the kids have been playing football in the hall again. their muddy boots are all over the floor. put them on the rack by the back door"
  tasks:
    - "placing put s | theme=them | goal=on the rack by the back door"
  note: "two plain statements of context, then the request"
- id: hj-0076
  text: "ive just got back from the shops and the bags are in the boot. bring them into the kitchen pls"
  tasks:
    - "bringing bring s | theme=them | goal=into the kitchen"
  note: "what the speaker did and where the bags are, said plainly, is context"
- id: hj-0077
  text: "I think the bags might still be in the boot. Bring them into the kitchen please."
  tasks:
    - "check_state be c | theme=the bags | location=in the boot"
    - "bringing Bring dp | theme=them->the bags | goal=into the kitchen"
  note: "the hedged place is the condition"
- id: hj-0078
  text: "grandma left her reading glasses somewhere in the lounge this morning, she needs them for the crossword. find them and take them up to her"
  tasks:
    - "searching find s | theme=them"
    - "bringing take s | theme=them | goal=up | beneficiary=to her"
  note: "what grandma did is context"
- id: hj-0079
  text: "grandma might have left her glasses in the lounge. if she has, take them up to her"
  tasks:
    - "check_state left c | theme=her glasses | location=in the lounge"
    - "check_state has c"
    - "bringing take dp | theme=them->her glasses | goal=up | beneficiary=to her"
  note: "a hedge about what someone did tests the state it left; 'if she has' restates it"
- id: hj-0080
  text: "someone switched the sprinkler on and the lawn is flooding. turn it off"
  tasks:
    - "switching turn s | theme=it | state=off"
  note: "narrative context with a task verb carries no task"
- id: hj-0081
  text: "the sprinkler out front could still be going. shut it off if it is"
  tasks:
    - "check_state be c | theme=the sprinkler | location=out front | state=going"
    - "switching shut dp | theme=it->the sprinkler | state=off"
    - "check_state is c | theme=it->the sprinkler"
- id: hj-0082
  text: "we had a power cut last night so the freezer's been off for a bit. its back on now. bring me the ice cream so i can check it"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the ice cream"
  note: "the story of the power cut is context"
- id: hj-0083
  text: "the freezer may have switched itself off in the power cut. have a look and if it has, switch it back on"
  tasks:
    - "check_state switched c | theme=the freezer | state=off"
    - "check_state look c"
    - "check_state has c"
    - "switching switch dp | theme=it->the freezer | state=on"
  note: "hedge, then a look and 'if it has' restating it: all merge"
- id: hj-0084
  text: "my husband parked the bikes in front of the shed door. move them onto the lawn so i can get the mower out"
  tasks:
    - "bringing move s | theme=them | goal=onto the lawn"
  note: "getting the mower out is the speaker's, inside a reason"
- id: hj-0085
  text: "the cat knocked the plant pot off the windowsill in the den, theres soil everywhere. put the pot back up there"
  tasks:
    - "placing put s | theme=the pot | goal=up there"
- id: hj-0086
  text: "i reckon the cat has knocked something over in the den. go and see, and if she has, pick it up"
  tasks:
    - "check_state knocked c | theme=something"
    - "motion go s"
    - "check_state see c"
    - "check_state has c"
    - "taking pick dp | theme=it->something"
- id: hj-0087
  text: "ok so the plumber is coming at ten. open the side gate for him and put the dog in the utility room"
  tasks:
    - "opening open s | theme=the side gate | beneficiary=for him"
    - "placing put s | theme=the dog | goal=in the utility room"
- id: hj-0088
  text: "the plumber might already be here. if he is, open the side gate for him"
  tasks:
    - "check_state be c | theme=the plumber | location=here"
    - "check_state is c | theme=he->the plumber"
    - "opening open dp | theme=the side gate | beneficiary=for him->the plumber"
- id: hj-0089
  text: "the heating came on by itself at five this morning. switch it off and leave it off"
  tasks:
    - "switching switch s | theme=it | state=off"
  note: "'leave it off' asks for no action"
- id: hj-0090
  text: "the twins said they shut the rabbit hutch but i doubt it. go check and if they didn't, shut it"
  tasks:
    - "motion go s"
    - "check_state check c"
    - "check_state did c"
    - "closing shut dn | theme=it"
  note: "what the twins said is context; 'if they didn't' restates the check negated"
- id: hj-0091
  text: "I'm fairly sure I left the landing window open when I went out. Shut it if I did."
  tasks:
    - "check_state left c | theme=the landing window | state=open"
    - "closing Shut dp | theme=it->the landing window"
    - "check_state did c"
- id: hj-0092
  text: "I left the landing window open this morning. Close it."
  tasks:
    - "closing Close s | theme=it"
  note: "said plainly, what the speaker did is context"
- id: hj-0093
  text: "pretty sure there's a bag of frozen peas in the bottom drawer of the freezer, bring it to me my knee is killing me"
  tasks:
    - "check_state 's c | theme=a bag of frozen peas | location=in the bottom drawer of the freezer"
    - "bringing bring dp | theme=it->a bag of frozen peas | beneficiary=to me"
- id: hj-0094
  text: "there's a bag of frozen peas in the bottom drawer of the freezer. bring it to me please"
  tasks:
    - "check_state 's c | theme=a bag of frozen peas | location=in the bottom drawer of the freezer"
    - "bringing bring dp | theme=it->a bag of frozen peas | beneficiary=to me"
  note: "an existential 'there's X' before a request on it is the condition (as 'there's a mug on the desk, bring it')"
- id: hj-0095
  text: "Switch the dehumidifier on in the cellar. If it won't come on, bring it up to the kitchen."
  tasks:
    - "switching Switch c | theme=the dehumidifier | state=on | location=in the cellar"
    - "bringing bring dn | theme=it->the dehumidifier | goal=up | beneficiary=to the kitchen"
  note: "a failure clause in the next sentence makes the command the condition"
- id: hj-0096
  text: "open the loft hatch. if it won't open, get the long pole from the landing cupboard"
  tasks:
    - "opening open c | theme=the loft hatch"
    - "taking get dn | theme=the long pole | source=from the landing cupboard"
  note: "'if it won't open' is a failure of the opening: no task of its own"
- id: hj-0097
  text: "put the casserole in the bottom oven. if there's no room in there, use the top one instead"
  tasks:
    - "placing put dp | theme=the casserole | goal=in the bottom oven"
    - "check_state 's c | theme=room | location=in there"
    - "placing use dn | theme=the top one"
  note: "'no room' is a negated condition of its own; 'instead' makes the put its positive branch"
- id: hj-0098
  text: "unscrew the lid off the pickle jar for me. if it wont budge bring it over and ill do it"
  tasks:
    - "opening unscrew c | theme=the lid | source=off the pickle jar"
    - "bringing bring dn | theme=it"
- id: hj-0099
  text: "Unlock the shed with the small key. If that doesn't work, try the big brass one. Then fetch the deckchairs."
  tasks:
    - "opening Unlock c | theme=the shed | manner=with the small key"
    - "opening try dn | theme=the big brass one"
    - "bringing fetch s | theme=the deckchairs"
  note: "the failure branch ends with the sentence; the fetch is top level"
- id: hj-0100
  text: "start the robot mower. no joy? then drag it back into the garage"
  tasks:
    - "switching start c | theme=the robot mower"
    - "bringing drag dn | theme=it->the robot mower | goal=into the garage"
  note: "'no joy?' is a bare failure clause"
- id: hj-0101
  text: "turn on the telly in the den. if nothing happens check the plug is switched on at the wall"
  tasks:
    - "switching turn c | state=on | theme=the telly | location=in the den"
    - "check_state check dn | theme=the plug | state=switched on"
- id: hj-0102
  text: "grab the stepladder from the garage and if you can't, bring me a chair from the kitchen"
  tasks:
    - "taking grab c | theme=the stepladder | source=from the garage"
    - "bringing bring dn | beneficiary=me | theme=a chair | source=from the kitchen"
- id: hj-0103
  text: "see if you can get the window in the nursery open, otherwise switch the fan on in there"
  tasks:
    - "opening get c | theme=the window in the nursery | state=open"
    - "switching switch dn | theme=the fan | state=on | location=in there"
  note: "'see if you can' frames an attempt"
- id: hj-0104
  text: "shove the back door shut, failing that put the wedge against it"
  tasks:
    - "closing shove c | theme=the back door"
    - "placing put dn | theme=the wedge | goal=against it->the back door"
- id: hj-0105
  text: "have a crack at opening the jam jar, if no luck just pass it to me"
  tasks:
    - "opening opening c | theme=the jam jar"
    - "bringing pass dn | theme=it->the jam jar | beneficiary=to me"
- id: hj-0106
  text: "try and switch the hot tub pump off, and if that doesnt work flip the breaker in the garage"
  tasks:
    - "switching switch c | theme=the hot tub pump | state=off"
    - "switching flip dn | theme=the breaker | location=in the garage"
- id: hj-0107
  text: "Try to find my good scissors in the craft drawer. Otherwise the kitchen ones will do, bring those."
  tasks:
    - "searching find c | theme=my good scissors | location=in the craft drawer"
    - "bringing bring dn | theme=those"
- id: hj-0108
  text: "close the velux in the loft. if you can't reach it, just close the loft door"
  tasks:
    - "closing close c | theme=the velux | location=in the loft"
    - "closing close dn | theme=the loft door"
- id: hj-0109
  text: "Move the sofa away from the radiator. Should it be too heavy, pull the armchair away instead."
  tasks:
    - "bringing Move dn | theme=the sofa | source=away from the radiator"
    - "check_state be c | theme=it->the sofa | state=heavy"
    - "bringing pull dp | theme=the armchair | source=away"
  note: "'too heavy' is a condition of its own; 'instead' makes the move its else-branch"
- id: hj-0110
  text: "boot up the laptop on my desk, if it doesnt turn on plug it in at the wall and after that bring me my headphones"
  tasks:
    - "switching boot c | theme=the laptop | state=up | location=on my desk"
    - "placing plug dn | theme=it->the laptop | goal=at the wall"
    - "bringing bring s | beneficiary=me | theme=my headphones"
- id: hj-0111
  text: "open the garage with the clicker. if that doesnt work there's a key on the hook by the back door, use that and then park yourself by the car"
  tasks:
    - "opening open c | theme=the garage | manner=with the clicker"
    - "opening use dn | theme=that"
    - "motion park s | goal=by the car"
  note: "the key's place is context"
- id: hj-0112
  text: "Turn the fairy lights on out on the balcony. If they don't light up, bring them in and put them on the kitchen table."
  tasks:
    - "switching Turn c | theme=the fairy lights | state=on | location=on the balcony"
    - "bringing bring dn | theme=them->the fairy lights | goal=in"
    - "placing put dn | theme=them->the fairy lights | goal=on the kitchen table"
- id: hj-0113
  text: "um if the router light is red switch it off and on again and then bring me my laptop"
  tasks:
    - "check_state is c | theme=the router light | state=red"
    - "switching switch dp | theme=it->the router light | state=off"
    - "bringing bring s | beneficiary=me | theme=my laptop"
  note: "'off and on again' is one switching"
- id: hj-0114
  text: "if the printer in the office is jammed open the front panel and take out the stuck paper"
  tasks:
    - "check_state is c | theme=the printer in the office | state=jammed"
    - "opening open dp | theme=the front panel"
    - "taking take dp | theme=the stuck paper"
- id: hj-0115
  text: "if the printer in the office is jammed open the front panel. i'll sort out the paper myself, you go back to the lounge"
  tasks:
    - "check_state is c | theme=the printer in the office | state=jammed"
    - "opening open dp | theme=the front panel"
    - "motion go s | goal=to the lounge"
  note: "what the speaker will do is no task"
- id: hj-0116
  text: "hey if the bird feeder is empty take the seed bag out to it and if the squirrels have been at it again close the shed door so they cant get the nuts"
  tasks:
    - "check_state is c | theme=the bird feeder | state=empty"
    - "bringing take dp | theme=the seed bag | goal=to it->the bird feeder"
    - "check_state been c | theme=the squirrels"
    - "closing close dp | theme=the shed door"
- id: hj-0117
  text: "if the toddler gate at the top of the stairs is open shut it, and also bring the laundry basket down"
  tasks:
    - "check_state is c | theme=the toddler gate at the top of the stairs | state=open"
    - "closing shut dp | theme=it->the toddler gate at the top of the stairs"
    - "bringing bring s | theme=the laundry basket | goal=down"
- id: hj-0118
  text: "If the compost caddy is full take it out to the compost bin and rinse it, then put it back under the sink"
  tasks:
    - "check_state is c | theme=the compost caddy | state=full"
    - "bringing take dp | theme=it->the compost caddy | goal=to the compost bin"
    - "placing put s | theme=it->the compost caddy | goal=under the sink"
  note: "rinsing is no task type; 'then' starts a new request"
- id: hj-0119
  text: "if there's a car in the way come and tell me, otherwise open the gates and switch the drive lights on"
  tasks:
    - "check_state 's c | theme=a car | location=in the way"
    - "motion come dp"
    - "opening open dn | theme=the gates"
    - "switching switch dn | theme=the drive lights | state=on"
  note: "'and' continues the else branch"
- id: hj-0120
  text: "if there's a car in the way come and tell me, otherwise open the gates. after that switch the drive lights on"
  tasks:
    - "check_state 's c | theme=a car | location=in the way"
    - "motion come dp"
    - "opening open dn | theme=the gates"
    - "switching switch s | theme=the drive lights | state=on"
- id: hj-0121
  text: "when the bread maker beeps take the loaf out and put it on the rack. because it'll be hot, use the gloves. and also switch the bread maker off"
  tasks:
    - "check_state beeps c | theme=the bread maker"
    - "taking take dp | theme=the loaf"
    - "placing put dp | theme=it->the loaf | goal=on the rack"
    - "switching switch s | theme=the bread maker | state=off"
  note: "using the gloves is no task type"
- id: hj-0122
  text: "if the lawn sprinkler's still going turn the outside tap off. it's been on since lunch. then bring the hose in"
  tasks:
    - "check_state going c | theme=the lawn sprinkler"
    - "switching turn dp | theme=the outside tap | state=off"
    - "bringing bring s | theme=the hose | goal=in"
- id: hj-0123
  text: "could you check the attic skylight please, its probably open. if it is close it and if not just switch the attic light off"
  tasks:
    - "check_state check c | theme=the attic skylight"
    - "check_state its c | state=open"
    - "check_state is c | theme=it->the attic skylight"
    - "closing close dp | theme=it->the attic skylight"
    - "switching switch dn | theme=the attic light | state=off"
  note: "a hedge ('its probably open') after the check; 'if it is' restates both"
- id: hj-0124
  text: "if the hamster cage door is open close it and check the hamster is inside. after that go to the kitchen"
  tasks:
    - "check_state is c | theme=the hamster cage door | state=open"
    - "closing close dp | theme=it->the hamster cage door"
    - "check_state check dp | theme=the hamster | state=inside"
    - "motion go s | goal=to the kitchen"
- id: hj-0125
  text: "if dad's car isn't in the garage open the garage door so he can drive straight in and turn the garage light on"
  tasks:
    - "check_state is c | theme=dad's car | location=in the garage"
    - "opening open dn | theme=the garage door"
    - "switching turn dn | theme=the garage light | state=on"
  note: "'so he can drive straight in' is a reason inside the clause; 'and' after it continues the branch"
- id: hj-0126
  text: "if the baby monitor is beeping bring it to me. and i also want the bottle from the fridge"
  tasks:
    - "check_state is c | theme=the baby monitor | state=beeping"
    - "bringing bring dp | theme=it->the baby monitor | beneficiary=to me"
    - "bringing want s | beneficiary=i | theme=the bottle | source=from the fridge"
  note: "'i want X' is a bringing request, outside the branch"
- id: hj-0127
  text: "if the spare room is cold put the oil heater on in there because my sister is staying tonight, and make sure the spare room window is shut"
  tasks:
    - "check_state is c | theme=the spare room | state=cold"
    - "switching put dp | theme=the oil heater | state=on | location=in there"
    - "closing shut s | theme=the spare room window"
  note: "after the reason, a new request"
- id: hj-0128
  text: "if the spare room is cold put the oil heater on in there and make sure the window is shut"
  tasks:
    - "check_state is c | theme=the spare room | state=cold"
    - "switching put dp | theme=the oil heater | state=on | location=in there"
    - "closing shut dp | theme=the window"
- id: hj-0129
  text: "If the pool cover is off, pull it back over the pool. Whatever you do, switch off the pool pump afterwards."
  tasks:
    - "check_state is c | theme=the pool cover | state=off"
    - "placing pull dp | theme=it->the pool cover | goal=over the pool"
    - "switching switch s | state=off | theme=the pool pump"
- id: hj-0130
  text: "if mum's asleep on the sofa put a blanket over her and switch the telly off, then come upstairs"
  tasks:
    - "check_state 's c | theme=mum | state=asleep | location=on the sofa"
    - "placing put dp | theme=a blanket | goal=over her->mum"
    - "switching switch dp | theme=the telly | state=off"
    - "motion come s | goal=upstairs"
- id: hj-0131
  text: "check the guinea pigs have hay. if they haven't take the hay bale out to the hutch"
  tasks:
    - "check_state check c | theme=the guinea pigs"
    - "check_state have@2 c"
    - "bringing take dn | theme=the hay bale | goal=to the hutch"
- id: hj-0132
  text: "see if the paint in the garage has dried. if it's still tacky, leave the door open and come back; if it's dry, shut the garage"
  tasks:
    - "check_state see c | theme=the paint in the garage | state=dried"
    - "check_state 's c | theme=it->the paint in the garage"
    - "motion come dn"
    - "check_state 's c | theme=it->the paint in the garage"
    - "closing shut dp | theme=the garage"
  note: "'tacky' is the negative branch, 'dry' the positive; 'leave the door open' asks for no action"
- id: hj-0133
  text: "check if the toaster is unplugged, and if its plugged in unplug it"
  tasks:
    - "check_state check c | theme=the toaster | state=unplugged"
    - "check_state its c | theme=it->the toaster"
    - "switching unplug dn | theme=it->the toaster"
- id: hj-0134
  text: "have a look if the patio doors are locked please, if they're unlocked lock them, if they're locked already come back"
  tasks:
    - "check_state look c | theme=the patio doors | state=locked"
    - "check_state 're c | theme=they->the patio doors"
    - "closing lock dn | theme=them->the patio doors"
    - "check_state 're c | theme=they->the patio doors"
    - "motion come dp"
- id: hj-0135
  text: "check whether the dishwasher is finished. if its still going leave it and bring me a clean mug from the cupboard instead"
  tasks:
    - "check_state check c | theme=the dishwasher | state=finished"
    - "check_state going c"
    - "bringing bring dn | beneficiary=me | theme=a clean mug | source=from the cupboard"
- id: hj-0136
  text: "see if the bathroom light is off. if someone's left it on turn it off"
  tasks:
    - "check_state see c | theme=the bathroom light | state=off"
    - "check_state left c | theme=it->the bathroom light"
    - "switching turn dn | theme=it->the bathroom light | state=off"
  note: "'left it on' restates 'off' negated"
- id: hj-0137
  text: "go check the nursery window's shut. if it's letting a draught in, close it"
  tasks:
    - "motion go s"
    - "check_state check c | theme=the nursery window | state=shut"
    - "check_state letting c | theme=it->the nursery window"
    - "closing close dn | theme=it->the nursery window"
  note: "a draught coming in restates 'shut' negated"
- id: hj-0138
  text: "see whether the fridge door is closed. it doesnt always shut properly. if it's open close it"
  tasks:
    - "check_state see c | theme=the fridge door | state=closed"
    - "check_state 's c | theme=it->the fridge door"
    - "closing close dn | theme=it->the fridge door"
  note: "the remark between is context"
- id: hj-0139
  text: "check if the car's been locked. if it hasn't been, lock it. if it has, put the keys on the hook"
  tasks:
    - "check_state check c | theme=the car | state=locked"
    - "check_state been c | theme=it->the car"
    - "closing lock dn | theme=it->the car"
    - "check_state has c"
    - "placing put dp | theme=the keys | goal=on the hook"
- id: hj-0140
  text: "are the garden lights on? if they're off switch them on, its getting dark"
  tasks:
    - "check_state are c | theme=the garden lights | state=on"
    - "check_state 're c | theme=they->the garden lights"
    - "switching switch dn | theme=them->the garden lights | state=on"
- id: hj-0141
  text: "if the weather's nice open all the windows upstairs and hang the duvet out on the line. then hoover, no, then come and find me in the kitchen"
  tasks:
    - "check_state 's c | theme=the weather | state=nice"
    - "opening open dp | theme=all the windows | location=upstairs"
    - "placing hang dp | theme=the duvet | goal=on the line"
    - "motion come s"
    - "searching find s | theme=me | location=in the kitchen"
  note: "the self-correction drops the hoovering"
- id: hj-0142
  text: "if there's any red wine left in the cellar bring a bottle up, if not bring the white from the fridge, and after that put two glasses on the table"
  tasks:
    - "check_state 's c | theme=any red wine | location=in the cellar"
    - "bringing bring dp | theme=a bottle | goal=up"
    - "bringing bring dn | theme=the white | source=from the fridge"
    - "placing put s | theme=two glasses | goal=on the table"
- id: hj-0143
  text: "if the bedroom blinds are still down, open them. it's a lovely morning. also put the kettle on"
  tasks:
    - "check_state are c | theme=the bedroom blinds | state=down"
    - "opening open dp | theme=them->the bedroom blinds"
    - "switching put s | theme=the kettle | state=on"
- id: hj-0144
  text: "when the pizza's ready take it out of the oven and turn the oven off and bring it to the sofa"
  tasks:
    - "check_state 's c | theme=the pizza | state=ready"
    - "taking take dp | theme=it->the pizza | source=out of the oven"
    - "switching turn dp | theme=the oven | state=off"
    - "bringing bring dp | theme=it->the pizza | goal=to the sofa"
  note: "three coordinated dependents of the one condition"
- id: hj-0145
  text: "when the pizza's ready take it out of the oven. The timer is set for ten minutes. Bring the plates in from the kitchen meanwhile."
  tasks:
    - "check_state 's c | theme=the pizza | state=ready"
    - "taking take dp | theme=it->the pizza | source=out of the oven"
    - "bringing Bring s | theme=the plates | goal=in | source=from the kitchen"
- id: hj-0146
  text: "if the kitchen bin smells take the bag out to the wheelie bin and put a new bag in because the old one is leaking"
  tasks:
    - "check_state smells c | theme=the kitchen bin"
    - "bringing take dp | theme=the bag | goal=to the wheelie bin"
    - "placing put dp | theme=a new bag | goal=in"
  note: "the reason after both tasks ends the sentence, not the branch"
- id: hj-0147
  text: "if the rug is wet take it outside and hang it over the fence, then put the bath mats on the radiator, and also turn the heating on"
  tasks:
    - "check_state is c | theme=the rug | state=wet"
    - "bringing take dp | theme=it->the rug | goal=outside"
    - "placing hang dp | theme=it->the rug | goal=over the fence"
    - "placing put s | theme=the bath mats | goal=on the radiator"
    - "switching turn s | theme=the heating | state=on"
- id: hj-0148
  text: "in case the delivery comes while im out, open the porch door and put the box inside. after that close it again"
  tasks:
    - "check_state comes c | theme=the delivery"
    - "opening open dp | theme=the porch door"
    - "placing put dp | theme=the box | goal=inside"
    - "closing close s | theme=it->the porch door"
  note: "the close after 'after that' runs in any case"
- id: hj-0149
  text: "as long as the baby's asleep you can hoover downstairs, and switch the dishwasher on too. then go up and check on her"
  tasks:
    - "check_state 's c | theme=the baby | state=asleep"
    - "switching switch dp | theme=the dishwasher | state=on"
    - "motion go s | goal=up"
    - "check_state check s | theme=her->the baby"
  note: "hoovering is no task type"
- id: hj-0150
  text: "provided the path is dry bring the bikes round to the front, otherwise leave them in the shed, and lock the shed either way"
  tasks:
    - "check_state is c | theme=the path | state=dry"
    - "bringing bring dp | theme=the bikes | goal=to the front"
    - "closing lock s | theme=the shed"
- id: hj-0151
  text: "if the cooker hood is on turn it off and shut the kitchen door behind you because the smoke alarm keeps going off"
  tasks:
    - "check_state is c | theme=the cooker hood | state=on"
    - "switching turn dp | theme=it->the cooker hood | state=off"
    - "closing shut dp | theme=the kitchen door"
- id: hj-0152
  text: "if my phone is on the desk in the study bring it down. also can you lock the front door, i forgot earlier"
  tasks:
    - "check_state is c | theme=my phone | location=on the desk in the study"
    - "bringing bring dp | theme=it->my phone | goal=down"
    - "closing lock s | theme=the front door"
- id: hj-0153
  text: "Check the back door is locked. If it isn't, lock it. Then check the gas is off."
  tasks:
    - "check_state Check c | theme=the back door | state=locked"
    - "check_state is@2 c | theme=it->the back door"
    - "closing lock dn | theme=it->the back door"
    - "check_state check s | theme=the gas | state=off"
- id: hj-0154
  text: "Shut the greenhouse door. If the latch is broken, just put a brick against it."
  tasks:
    - "closing Shut dn | theme=the greenhouse door"
    - "check_state is c | theme=the latch | state=broken"
    - "placing put dp | theme=a brick | goal=against it->the greenhouse door"
  note: "'just' makes the shut the other branch of the later condition"
- id: hj-0155
  text: "turn the hot water on. if nothing happens, flick the boiler switch by the stairs off and on"
  tasks:
    - "switching turn c | theme=the hot water | state=on"
    - "switching flick dn | theme=the boiler switch | location=by the stairs | state=off"
- id: hj-0156
  text: "take the recycling out. if the box is overflowing, bring the spare bag from the garage too"
  tasks:
    - "bringing take s | theme=the recycling | goal=out"
    - "check_state is c | theme=the box | state=overflowing"
    - "bringing bring dp | theme=the spare bag | source=from the garage"
  note: "no 'instead': the take is a plain command before a new condition"
- id: hj-0157
  text: "have a go at getting the drawer in the desk open. if it's locked, the key is in the pen pot, use it. and then pass me the stapler from inside"
  tasks:
    - "opening getting s | theme=the drawer in the desk | state=open"
    - "check_state 's c | theme=it->the drawer in the desk | state=locked"
    - "opening use dp | theme=it"
    - "bringing pass s | beneficiary=me | theme=the stapler | source=from inside"
  note: "'if it's locked' is a condition of its own; the key's place is context"
- id: hj-0158
  text: "try turning the radio down, otherwise just switch it off"
  tasks:
    - "switching turning c | theme=the radio | state=down"
    - "switching switch dn | theme=it->the radio | state=off"
- id: hj-0159
  text: "could u have a look for my gloves in the car, if they arent there try the hall cupboard"
  tasks:
    - "searching look s | theme=my gloves | location=in the car"
    - "check_state are c | theme=they->my gloves | location=there->in the car"
    - "searching try dn | location=the hall cupboard"
- id: hj-0160
  text: "look for the torch in the kitchen drawer. if you can't spot it in there, bring me the candles and the matches instead"
  tasks:
    - "searching look c | theme=the torch | location=in the kitchen drawer"
    - "searching spot c | theme=it->the torch | location=in there->in the kitchen drawer"
    - "bringing bring dn | beneficiary=me | theme=the candles and the matches"
- id: hj-0161
  text: "Lift the cat flap lock. If it's rusted shut, leave it and bring me the oil can from the shed."
  tasks:
    - "opening Lift c | theme=the cat flap lock"
    - "bringing bring dn | beneficiary=me | theme=the oil can | source=from the shed"
  note: "'rusted shut' is a failure of the lift; 'leave it' is no task"
- id: hj-0162
  text: "go to the porch and try to shut the storm door. no good? then put the bench against it"
  tasks:
    - "motion go s | goal=to the porch"
    - "closing shut c | theme=the storm door"
    - "placing put dn | theme=the bench | goal=against it->the storm door"
- id: hj-0163
  text: "pull the curtains in the lounge shut. if the rail comes down again, just leave them and switch the lamp on"
  tasks:
    - "closing pull dn | theme=the curtains | location=in the lounge"
    - "check_state comes c | theme=the rail | state=down"
    - "switching switch dp | theme=the lamp | state=on"
  note: "'just' makes the pull the other branch; 'leave them' is no task"
- id: hj-0164
  text: "Hang my coat on the peg in the hall. If the pegs are all taken, put it over the banister."
  tasks:
    - "placing Hang dn | theme=my coat | goal=on the peg in the hall"
    - "check_state are c | theme=the pegs | state=taken"
    - "placing put dp | theme=it->my coat | goal=over the banister"
  note: "a full place: the first placing is the other branch"
- id: hj-0165
  text: "bring the deckchairs out to the lawn. if you cant manage them both, just bring one"
  tasks:
    - "bringing bring c | theme=the deckchairs | goal=to the lawn"
    - "bringing bring dn | theme=one"
  note: "'if you cant manage' is a bare failure of the bringing"
- id: hj-0166
  text: "robot if the tumble dryer's finished fold—sorry, just pull the sheets out and drop them in the basket, then carry the basket up to my room"
  tasks:
    - "check_state finished c | theme=the tumble dryer"
    - "taking pull dp | theme=the sheets"
    - "placing drop dp | theme=them->the sheets | goal=in the basket"
    - "bringing carry s | theme=the basket | goal=to my room"
- id: hj-0167
  text: "if the hens have laid collect the eggs and bring them in, and also top up their water, no, just close the coop"
  tasks:
    - "check_state laid c | theme=the hens"
    - "taking collect dp | theme=the eggs"
    - "bringing bring dp | theme=them->the eggs | goal=in"
    - "closing close s | theme=the coop"
- id: hj-0168
  text: "if its sunny tomorrow morning open the conservatory blinds and the roof vent. if its raining leave them"
  tasks:
    - "check_state its c | state=sunny"
    - "opening open dp | theme=the conservatory blinds and the roof vent"
    - "check_state its c | state=raining"
  note: "the second condition has nothing to do; coordinated themes are one task"
- id: hj-0169
  text: "Switch off the lights in the garage if nobody's in there. Also bring the jump leads in from the car."
  tasks:
    - "switching Switch dp | state=off | theme=the lights | location=in the garage"
    - "check_state 's c | theme=nobody | location=in there"
    - "bringing bring s | theme=the jump leads | goal=in | source=from the car"
- id: hj-0170
  text: "if the sun's on the telly screen pull the blind down, because we're watching the match later, and put the beers in the fridge"
  tasks:
    - "check_state 's c | theme=the sun | location=on the telly screen"
    - "closing pull dp | theme=the blind"
    - "placing put s | theme=the beers | goal=in the fridge"
  note: "the reason ends the branch; the beers are a new request"
- id: hj-0171
  text: "if the kids' shoes are in the hall put them in the shoe box and put the box under the stairs"
  tasks:
    - "check_state are c | theme=the kids' shoes | location=in the hall"
    - "placing put dp | theme=them->the kids' shoes | goal=in the shoe box"
    - "placing put dp | theme=the box | goal=under the stairs"
- id: hj-0172
  text: "if the smoke alarm's beeping take the battery out of it and bring it to me. after that come back to the lounge"
  tasks:
    - "check_state beeping c | theme=the smoke alarm"
    - "taking take dp | theme=the battery | source=out of it->the smoke alarm"
    - "bringing bring dp | theme=it->the battery | beneficiary=to me"
    - "motion come s | goal=to the lounge"
- id: hj-0173
  text: "when grandpa wakes up from his nap bring him a cup of tea and the newspaper. before that, close the curtains in the den"
  tasks:
    - "check_state wakes c | theme=grandpa"
    - "bringing bring dp | beneficiary=him->grandpa | theme=a cup of tea and the newspaper"
    - "closing close s | theme=the curtains | location=in the den"
- id: hj-0174
  text: "if the laundry basket in the bathroom is full bring it down to the utility room and put a wash on. also open the bathroom window its steamy in there"
  tasks:
    - "check_state is c | theme=the laundry basket in the bathroom | state=full"
    - "bringing bring dp | theme=it->the laundry basket in the bathroom | goal=down | beneficiary=to the utility room"
    - "switching put dp | theme=a wash | state=on"
    - "opening open s | theme=the bathroom window"
- id: hj-0175
  text: "If the lights in the cellar are on, switch them off. If the cellar door is open, close it. Then come upstairs."
  tasks:
    - "check_state are c | theme=the lights in the cellar | state=on"
    - "switching switch dp | theme=them->the lights in the cellar | state=off"
    - "check_state is c | theme=the cellar door | state=open"
    - "closing close dp | theme=it->the cellar door"
    - "motion come s | goal=upstairs"
- id: hj-0177
  text: "if the dog's barking at the back door open it for him and close it again once he's out. and dont forget to bring his ball in later"
  tasks:
    - "check_state barking c | theme=the dog | location=at the back door"
    - "opening open dp | theme=it | beneficiary=for him->the dog"
    - "closing close dp | theme=it"
    - "bringing bring s | theme=his ball | goal=in"
- id: hj-0178
  text: "Check whether the paddling pool is full. If it's empty, bring the hose over. If it's full, put the net over it."
  tasks:
    - "check_state Check c | theme=the paddling pool | state=full"
    - "check_state 's c | theme=it->the paddling pool"
    - "bringing bring dn | theme=the hose | goal=over"
    - "check_state 's c | theme=it->the paddling pool"
    - "placing put dp | theme=the net | goal=over it->the paddling pool"
  note: "'empty' says no, 'full' says yes: both restate the check and merge"
- id: hj-0180
  text: "check if the bath water is still warm. if it's gone cold pull the plug out and bring me a towel"
  tasks:
    - "check_state check c | theme=the bath water | state=warm"
    - "check_state gone c | theme=it->the bath water"
    - "taking pull dn | theme=the plug"
    - "bringing bring dn | beneficiary=me | theme=a towel"
- id: hj-0181
  text: "check the front door's shut properly, and if its not close it. also lock it while ur there"
  tasks:
    - "check_state check c | theme=the front door | state=shut"
    - "check_state its c"
    - "closing close dn | theme=it->the front door"
    - "closing lock s | theme=it->the front door"
- id: hj-0182
  text: "is the back gate bolted? if it's been left unbolted, bolt it"
  tasks:
    - "check_state is c | theme=the back gate | state=bolted"
    - "check_state left c | theme=it->the back gate"
    - "closing bolt dn | theme=it->the back gate"
- id: hj-0183
  text: "look in the fruit bowl and see if the bananas are ripe. if they're still green bring me an apple instead, and if they're ready bring me one of those"
  tasks:
    - "searching look s | location=in the fruit bowl"
    - "check_state see c | theme=the bananas | state=ripe"
    - "check_state 're c | theme=they->the bananas"
    - "bringing bring dn | beneficiary=me | theme=an apple"
    - "check_state 're c | theme=they->the bananas"
    - "bringing bring dp | beneficiary=me | theme=one of those"
- id: hj-0184
  text: "go and check if the kids are asleep. if they're still awake tell them— no, just switch off their light. if they're asleep come back down"
  tasks:
    - "motion go s"
    - "check_state check c | theme=the kids | state=asleep"
    - "check_state 're c | theme=they->the kids"
    - "switching switch dn | state=off | theme=their light"
    - "check_state 're c | theme=they->the kids"
    - "motion come dp | goal=down"
- id: hj-0185
  text: "check whether the side door is bolted. if it's open shut it and bolt it. either way bring me the back door key"
  tasks:
    - "check_state check c | theme=the side door | state=bolted"
    - "check_state 's c | theme=it->the side door"
    - "closing shut dn | theme=it->the side door"
    - "closing bolt dn | theme=it->the side door"
    - "bringing bring s | beneficiary=me | theme=the back door key"
- id: hj-0186
  text: "see if the greenhouse is warm enough. if it's chilly in there close the vents, if it's baking open the door"
  tasks:
    - "check_state see c | theme=the greenhouse | state=warm enough"
    - "check_state 's c | theme=it"
    - "closing close dn | theme=the vents"
    - "check_state 's c | theme=it"
    - "opening open dp | theme=the door"
  note: "'chilly' says not warm enough; 'baking' says warm enough (and more)"
- id: hj-0188
  text: "check whether the dog is inside. if he's still out in the garden call—sorry, open the back door for him"
  tasks:
    - "check_state check c | theme=the dog | state=inside"
    - "check_state 's c | theme=he->the dog"
    - "opening open dn | theme=the back door | beneficiary=for him->the dog"
- id: hj-0189
  text: "see whether the cat's got food. if she hasn't, put some biscuits in her bowl"
  tasks:
    - "check_state see c | theme=the cat"
    - "check_state has c"
    - "placing put dn | theme=some biscuits | goal=in her bowl"
- id: hj-0190
  text: "ok robot if the car windows are down wind them up and lock the car, cause it's meant to rain, and bring my sunglasses in from the glovebox"
  tasks:
    - "check_state are c | theme=the car windows | state=down"
    - "closing wind dp | theme=them->the car windows"
    - "closing lock dp | theme=the car"
    - "bringing bring s | theme=my sunglasses | goal=in | source=from the glovebox"
- id: hj-0191
  text: "if the bedside lamp in the guest room is broken take it down to the garage. then bring the spare lamp from the loft and put it on the bedside table"
  tasks:
    - "check_state is c | theme=the bedside lamp in the guest room | state=broken"
    - "bringing take dp | theme=it->the bedside lamp in the guest room | goal=down | beneficiary=to the garage"
    - "bringing bring s | theme=the spare lamp | source=from the loft"
    - "placing put s | theme=it->the spare lamp | goal=on the bedside table"
- id: hj-0192
  text: "If you see my keys on the sideboard, bring them. If you can't see them there, look in my coat pockets, and after that switch the hall light off."
  tasks:
    - "searching see c | theme=my keys | location=on the sideboard"
    - "bringing bring dp | theme=them->my keys"
    - "searching see c | theme=them->my keys | location=there->on the sideboard"
    - "searching look dn | location=in my coat pockets"
    - "switching switch s | theme=the hall light | state=off"
  note: "'if you can't see them there' restates the search negated and merges"
- id: hj-0193
  text: "when mum gets home open the garage for her and help her with the bags, bring them into the kitchen"
  tasks:
    - "check_state gets c | theme=mum | state=home"
    - "opening open dp | theme=the garage | beneficiary=for her->mum"
    - "bringing bring dp | theme=them | goal=into the kitchen"
  note: "helping is no task; the bring is coordinated under the condition"
- id: hj-0194
  text: "if the baby wakes up bring her down to me. i'll be in the garden. otherwise leave her and fold—no, put the washing away in the airing cupboard"
  tasks:
    - "check_state wakes c | theme=the baby"
    - "bringing bring dp | theme=her->the baby | goal=down | beneficiary=to me"
    - "placing put dn | theme=the washing | goal=in the airing cupboard"
  note: "where the speaker will be is context; 'otherwise' still opens the else branch"
- id: hj-0195
  text: "if there's washing up in the sink put it in the dishwasher and switch the dishwasher on and then wipe, sorry, just put the kettle on"
  tasks:
    - "check_state 's c | theme=washing up | location=in the sink"
    - "placing put dp | theme=it->washing up | goal=in the dishwasher"
    - "switching switch dp | theme=the dishwasher | state=on"
    - "switching put s | theme=the kettle | state=on"
- id: hj-0196
  text: "if the guests arrive before im back open the door for them and put the fire on in the lounge. i'll be back by eight"
  tasks:
    - "check_state arrive c | theme=the guests"
    - "opening open dp | theme=the door | beneficiary=for them->the guests"
    - "switching put dp | theme=the fire | state=on | location=in the lounge"
- id: hj-0197
  text: "if the shopping comes put the frozen stuff in the freezer straight away, the rest can wait. and also text me—no, just come and find me"
  tasks:
    - "check_state comes c | theme=the shopping"
    - "placing put dp | theme=the frozen stuff | goal=in the freezer"
    - "motion come s"
    - "searching find s | theme=me"
- id: hj-0198
  text: "if the snow's settled on the path bring the salt from the garage and put some on the steps. after that close the garage"
  tasks:
    - "check_state settled c | theme=the snow | location=on the path"
    - "bringing bring dp | theme=the salt | source=from the garage"
    - "placing put dp | theme=some | goal=on the steps"
    - "closing close s | theme=the garage"
- id: hj-0199
  text: "the bathroom tap was dripping all night. I think the washer's gone. turn the water off under the sink"
  tasks:
    - "check_state gone c | theme=the washer"
    - "switching turn dp | theme=the water | state=off | location=under the sink"
  note: "the night's dripping is context; the hedge about the washer is the condition"
- id: hj-0200
  text: "the bathroom tap was dripping all night, it kept me awake. turn the water off under the sink"
  tasks:
    - "switching turn s | theme=the water | state=off | location=under the sink"
- id: hj-0201
  text: "our neighbour dropped off a parcel for us, its on the doorstep. bring it in and put it on the hall table"
  tasks:
    - "bringing bring s | theme=it | goal=in"
    - "placing put s | theme=it | goal=on the hall table"
  note: "the neighbour's doing and the parcel's place, said plainly, are context"
- id: hj-0202
  text: "our neighbour might have left a parcel on the doorstep. if she has, bring it in"
  tasks:
    - "check_state left c | theme=a parcel | location=on the doorstep"
    - "check_state has c"
    - "bringing bring dp | theme=it->a parcel | goal=in"
- id: hj-0203
  text: "i've put the lasagne in the oven. in half an hour take it out and put it on the side"
  tasks:
    - "taking take s | theme=it"
    - "placing put s | theme=it | goal=on the side"
  note: "what the speaker did is context; 'in half an hour' only says when"
- id: hj-0204
  text: "i think the lasagne might be done. if it's bubbling take it out"
  tasks:
    - "check_state be c | theme=the lasagne | state=done"
    - "check_state bubbling c | theme=it->the lasagne"
    - "taking take dp | theme=it->the lasagne"
  note: "'bubbling' restates 'done' in other words and merges"
- id: hj-0205
  text: "my son's friends are coming round at four. they always leave their bikes on the lawn. put them by the shed when they arrive"
  tasks:
    - "placing put dp | theme=them | goal=by the shed"
    - "check_state arrive c | theme=they"
  note: "the two statements are context"
- id: hj-0206
  text: "the window cleaner's been and left the side gate open. close it and put the bin back against it"
  tasks:
    - "closing close s | theme=it"
    - "placing put s | theme=the bin | goal=against it"
- id: hj-0207
  text: "the window cleaner may have left the side gate open, have a look and shut it if he did"
  tasks:
    - "check_state left c | theme=the side gate | state=open"
    - "check_state look c"
    - "closing shut dp | theme=it->the side gate"
    - "check_state did c"
- id: hj-0208
  text: "apparently the front garden light has been on all day. switch it off"
  tasks:
    - "switching switch s | theme=it | state=off"
  note: "a report from someone else, said as fact: context, not a hedge"
- id: hj-0209
  text: "the front garden light could have been on all day. switch it off if it is"
  tasks:
    - "check_state been c | theme=the front garden light | state=on"
    - "switching switch dp | theme=it->the front garden light | state=off"
    - "check_state is c | theme=it->the front garden light"
- id: hj-0211
  text: "pop the dinner plates in the warming drawer. if that doesn't work, just stack them by the hob"
  tasks:
    - "placing pop c | theme=the dinner plates | goal=in the warming drawer"
    - "placing stack dn | theme=them->the dinner plates | goal=by the hob"
- id: hj-0212
  text: "Lock the car with the remote. Should the remote not work, lock it with the key from the hall drawer. Afterwards put the key back."
  tasks:
    - "closing Lock c | theme=the car | manner=with the remote"
    - "closing lock dn | theme=it->the car | manner=with the key from the hall drawer"
    - "placing put s | theme=the key | goal=back"
- id: hj-0213
  text: "ring the—no, open the front gate with the keypad. if the code's wrong, go and get the spare fob from the key box"
  tasks:
    - "opening open c | theme=the front gate | manner=with the keypad"
    - "motion go dn"
    - "taking get dn | theme=the spare fob | source=from the key box"
  note: "a wrong code is a failure of the opening"
- id: hj-0214
  text: "water the herbs—no sorry, bring the herb pots in from the windowsill. if they're too heavy, just bring the basil"
  tasks:
    - "bringing bring dn | theme=the herb pots | goal=in | source=from the windowsill"
    - "check_state 're c | theme=they->the herb pots | state=heavy"
    - "bringing bring dp | theme=the basil"
  note: "'just' turns the first bring into the other branch"
- id: hj-0215
  text: "Try and get the lid off the paint tin with a screwdriver. If that's no good, bring the tin to me. Either way put the screwdriver back in the toolbox."
  tasks:
    - "taking get c | theme=the lid | source=off the paint tin | manner=with a screwdriver"
    - "bringing bring dn | theme=the tin | beneficiary=to me"
    - "placing put s | theme=the screwdriver | goal=in the toolbox"
- id: hj-0216
  text: "plug my phone in by the bed. if the charger isn't there, it'll be in the kitchen, use that one"
  tasks:
    - "placing plug s | theme=my phone | goal=by the bed"
    - "check_state is c | theme=the charger | location=there"
    - "placing use dn | theme=that one"
  note: "where the charger will be is context; the charger is a new test"
- id: hj-0217
  text: "please put the milk in the fridge door. if it won't fit there, put it on the bottom shelf instead"
  tasks:
    - "placing put c | theme=the milk | goal=in the fridge door"
    - "placing put dn | theme=it->the milk | goal=on the bottom shelf"
  note: "'if it won't fit there' is a failure of the put"
- id: hj-0218
  text: "if the lounge is a tip pick the toys up off the floor and put them in the toy box, because the in-laws are coming, and then plump—no, just open the lounge window"
  tasks:
    - "check_state is c | theme=the lounge | state=a tip"
    - "taking pick dp | theme=the toys | source=off the floor"
    - "placing put dp | theme=them->the toys | goal=in the toy box"
    - "opening open s | theme=the lounge window"
- id: hj-0219
  text: "if the bathroom bin's full take the bag out and put it in the big bin outside. also bring the loo rolls up from the garage"
  tasks:
    - "check_state 's c | theme=the bathroom bin | state=full"
    - "taking take dp | theme=the bag"
    - "placing put dp | theme=it->the bag | goal=in the big bin outside"
    - "bringing bring s | theme=the loo rolls | goal=up | source=from the garage"
- id: hj-0220
  text: "if the rain's stopped open the back door and let some air in and switch the extractor fan off"
  tasks:
    - "check_state stopped c | theme=the rain"
    - "opening open dp | theme=the back door"
    - "switching switch dp | theme=the extractor fan | state=off"
  note: "letting air in is no task; the switch is still under the condition"
- id: hj-0221
  text: "if the rain's stopped open the back door. i'm going to do some baking so switch the oven on too"
  tasks:
    - "check_state stopped c | theme=the rain"
    - "opening open dp | theme=the back door"
    - "switching switch s | theme=the oven | state=on"
- id: hj-0222
  text: "Check the rabbit hutch is latched. If it's come undone, latch it and count the rabbits—sorry, just latch it."
  tasks:
    - "check_state Check c | theme=the rabbit hutch | state=latched"
    - "check_state come c | theme=it->the rabbit hutch"
    - "closing latch dn | theme=it->the rabbit hutch"
  note: "'come undone' restates 'latched' negated; the correction leaves one latch"
- id: hj-0223
  text: "see whether the oven's preheated. if it's still cold, turn it up to two hundred, and if it's hot put the tray in"
  tasks:
    - "check_state see c | theme=the oven | state=preheated"
    - "check_state 's c | theme=it->the oven"
    - "switching turn dn | theme=it->the oven | state=up"
    - "check_state 's c | theme=it->the oven"
    - "placing put dp | theme=the tray | goal=in"
- id: hj-0224
  text: "check the cot in the nursery. if the sheet's wet change—no, take it off and bring it down to the washer"
  tasks:
    - "check_state check s | theme=the cot | location=in the nursery"
    - "check_state 's c | theme=the sheet | state=wet"
    - "taking take dp | theme=it->the sheet"
    - "bringing bring dp | theme=it->the sheet | goal=down | beneficiary=to the washer"
  note: "a plain look, then a new condition on the sheet"
- id: hj-0225
  text: "is the car charger plugged in? if it's come out of the socket push it back in"
  tasks:
    - "check_state is c | theme=the car charger | state=plugged in"
    - "check_state come c | theme=it->the car charger | source=out of the socket"
    - "placing push dn | theme=it->the car charger | goal=in"
- id: hj-0226
  text: "Check if the hose is wound up. If it's lying all over the lawn, wind it back onto the reel."
  tasks:
    - "check_state Check c | theme=the hose | state=wound up"
    - "check_state lying c | theme=it->the hose | location=all over the lawn"
    - "placing wind dn | theme=it->the hose | goal=onto the reel"
- id: hj-0227
  text: "try to find my wallet in my work bag, and if it's not in there, check the car. afterwards bring me the bag"
  tasks:
    - "searching find s | theme=my wallet | location=in my work bag"
    - "check_state 's c | theme=it->my wallet | location=in there->in my work bag"
    - "searching check dn | location=the car"
    - "bringing bring s | beneficiary=me | theme=the bag"
- id: hj-0228
  text: "Shut the conservatory door. If the cat is in there, leave it open a crack instead so she can get out."
  tasks:
    - "closing Shut dn | theme=the conservatory door"
    - "check_state is c | theme=the cat | location=in there"
  note: "'instead': the shut is the other branch; leaving it open asks for no action"
- id: hj-0231
  text: "put the flowers in the tall vase. if it's cracked, use a jug instead"
  tasks:
    - "placing put dn | theme=the flowers | goal=in the tall vase"
    - "check_state 's c | theme=it | state=cracked"
    - "placing use dp | theme=a jug"
- id: hj-0232
  text: "if the cellar light's on switch it off and shut the cellar door. then bring up a bag of potatoes"
  tasks:
    - "check_state 's c | theme=the cellar light | state=on"
    - "switching switch dp | theme=it->the cellar light | state=off"
    - "closing shut dp | theme=the cellar door"
    - "bringing bring s | goal=up | theme=a bag of potatoes"
- id: hj-0233
  text: "if the recycling's been collected bring the box back up the drive and put it by the garage and also bring the green bin in"
  tasks:
    - "check_state collected c | theme=the recycling"
    - "bringing bring dp | theme=the box | goal=up the drive"
    - "placing put dp | theme=it->the box | goal=by the garage"
    - "bringing bring s | theme=the green bin | goal=in"
- id: hj-0234
  text: "if the front porch is wet put the doormat inside because it'll get soaked, then switch the porch light on"
  tasks:
    - "check_state is c | theme=the front porch | state=wet"
    - "placing put dp | theme=the doormat | goal=inside"
    - "switching switch s | theme=the porch light | state=on"
- id: hj-0235
  text: "if the pan on the hob is boiling over turn the ring down and take the lid off"
  tasks:
    - "check_state boiling c | theme=the pan on the hob"
    - "switching turn dp | theme=the ring | state=down"
    - "taking take dp | theme=the lid"
- id: hj-0236
  text: "if the pan on the hob is boiling over turn the ring down. after that lay the table for four"
  tasks:
    - "check_state boiling c | theme=the pan on the hob"
    - "switching turn dp | theme=the ring | state=down"
  note: "laying the table is no task type"
- id: hj-0237
  text: "check whether the garage freezer is running. if its silent, flip the switch on the socket, and then bring me a tub of ice cream from it"
  tasks:
    - "check_state check c | theme=the garage freezer | state=running"
    - "check_state silent c"
    - "switching flip dn | theme=the switch | location=on the socket"
    - "bringing bring s | beneficiary=me | theme=a tub of ice cream | source=from it->the garage freezer"
  note: "'silent' restates 'running' negated; ', and then' ends the branch"
- id: hj-0238
  text: "see if the toilet roll holder in the downstairs loo is empty. if there's none left put a new roll on"
  tasks:
    - "check_state see c | theme=the toilet roll holder in the downstairs loo | state=empty"
    - "check_state 's c"
    - "placing put dp | theme=a new roll | goal=on"
  note: "'none left' says yes to 'empty'"
- id: hj-0239
  text: "check the hot tub cover is on. if it's been blown off put it back on"
  tasks:
    - "check_state check c | theme=the hot tub cover | state=on"
    - "check_state blown c | theme=it->the hot tub cover"
    - "placing put dn | theme=it->the hot tub cover | goal=on"
- id: hj-0240
  text: "see if the porch is clear. if there are parcels piled up bring them in, if it's empty just lock the door"
  tasks:
    - "check_state see c | theme=the porch | state=clear"
    - "check_state are c"
    - "bringing bring dn | theme=them | goal=in"
    - "check_state 's c | theme=it->the porch"
    - "closing lock dp | theme=the door"
- id: hj-0241
  text: "close the garage door with the button. if it gets stuck halfway, pull it down by hand"
  tasks:
    - "closing close c | theme=the garage door | manner=with the button"
    - "closing pull dn | theme=it->the garage door | state=down | manner=by hand"
  note: "getting stuck is a failure of the closing"
- id: hj-0242
  text: "try and turn the shower on in the ensuite. if no hot water comes out, switch the boiler on in the airing cupboard"
  tasks:
    - "switching turn c | theme=the shower | state=on | location=in the ensuite"
    - "switching switch dn | theme=the boiler | state=on | location=in the airing cupboard"
- id: hj-0243
  text: "open the bottle of wine on the side. if the cork snaps, bring me the other bottle from the rack"
  tasks:
    - "opening open c | theme=the bottle of wine | location=on the side"
    - "bringing bring dn | beneficiary=me | theme=the other bottle | source=from the rack"
- id: hj-0244
  text: "fetch the big torch from the cupboard under the stairs and if it's flat bring the small one instead"
  tasks:
    - "bringing fetch dn | theme=the big torch | source=from the cupboard under the stairs"
    - "check_state 's c | theme=it->the big torch | state=flat"
    - "bringing bring dp | theme=the small one"
