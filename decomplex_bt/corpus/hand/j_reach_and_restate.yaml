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
  text: "when the dryer beeps take the towels out and hang them on the rail in the bathroom"
  tasks:
    - "check_state beeps c | theme=the dryer"
    - "taking take dp | theme=the towels"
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
  text: "if the dishwasher's done take the glasses out and put them in the top cupboard and after that switch the kitchen light off"
  tasks:
    - "check_state done c | theme=the dishwasher"
    - "taking take dp | theme=the glasses"
    - "placing put dp | theme=them->the glasses | goal=in the top cupboard"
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
  text: "close the curtains and put the big lamp on if it's getting dark"
  tasks:
    - "closing close dp | theme=the curtains"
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
