# Hand-written corpus C: everyday speech and chat style. Contractions at
# lexical units ("isn't" -> is, "door's" -> 's), lower case, no punctuation,
# "pls", "u", "thx", run-on commas, "oh and", "actually", self-corrections.
- id: hc-0001
  text: "can u bring me my glasses pls"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my glasses"
  note: "chat style, no punctuation"
- id: hc-0002
  text: "hey robot, go to the kitchen"
  tasks:
    - "motion go s | goal=to the kitchen"
- id: hc-0003
  text: "could ya turn the tv off thx"
  tasks:
    - "switching turn s | theme=the tv | state=off"
- id: hc-0004
  text: "If the door's open, close it."
  tasks:
    - "check_state 's c | theme=the door | state=open"
    - "closing close dp | theme=it->the door"
  note: "contracted copula 's is the check_state lexical unit"
- id: hc-0005
  text: "if the tv's still on switch it off pls"
  tasks:
    - "check_state 's c | theme=the tv | state=on"
    - "switching switch dp | theme=it->the tv | state=off"
- id: hc-0006
  text: "Get me the remote. It's probably on the couch."
  tasks:
    - "bringing Get dp | beneficiary=me | theme=the remote"
    - "check_state 's c | theme=It->the remote | location=on the couch"
  note: "hedge after the request"
- id: hc-0007
  text: "I'm pretty sure my keys are by the door, can you grab them for me?"
  tasks:
    - "check_state are c | theme=my keys | location=by the door"
    - "bringing grab dp | theme=them->my keys | beneficiary=for me"
  note: "hedged condition with I'm"
- id: hc-0008
  text: "there's a mug on the desk, bring it to the kitchen"
  tasks:
    - "check_state 's c | theme=a mug | location=on the desk"
    - "bringing bring dp | theme=it->a mug | goal=to the kitchen"
  note: "existential there's as condition"
- id: hc-0009
  text: "Look for my phone on the sofa, and if it isn't there, check the bedroom."
  tasks:
    - "searching Look c | theme=my phone | location=on the sofa"
    - "check_state is c | theme=it->my phone | location=there->on the sofa"
    - "searching check dn | location=the bedroom"
  note: "negative condition with isn't after a search: a check_state of its own"
- id: hc-0010
  text: "if the fridge is open close it, if it isn't leave it"
  tasks:
    - "check_state is c | theme=the fridge | state=open"
    - "closing close dp | theme=it->the fridge"
    - "check_state is c | theme=it->the fridge"
  note: "restatement 'if it isn't' merges; 'leave it' is no task"
- id: hc-0011
  text: "don't forget to turn off the lamp"
  tasks:
    - "switching turn s | state=off | theme=the lamp"
  note: "don't forget is no negation of the task"
- id: hc-0012
  text: "pls open the wardrobe"
  tasks:
    - "opening open s | theme=the wardrobe"
- id: hc-0013
  text: "shut the cupboard would ya"
  tasks:
    - "closing shut s | theme=the cupboard"
- id: hc-0014
  text: "Find my pen, if you can't find it, bring me a pencil."
  tasks:
    - "searching Find c | theme=my pen"
    - "searching find c | theme=it->my pen"
    - "bringing bring dn | beneficiary=me | theme=a pencil"
  note: "restated failure 'if you can't find it' merges"
- id: hc-0015
  text: "couldn't find it? then check the bedroom"
  tasks:
    - "searching find c | theme=it"
    - "searching check dn | location=the bedroom"
  note: "couldn't + question as a failure condition; the search is the condition"
- id: hc-0016
  text: "you'll find the remote on the couch, bring it over here"
  tasks:
    - "searching find c | theme=the remote | location=on the couch"
    - "bringing bring dp | theme=it->the remote | goal=here"
- id: hc-0017
  text: "take the towel off the bathroom shelf"
  tasks:
    - "taking take s | theme=the towel | source=off the bathroom shelf"
- id: hc-0018
  text: "put the book back on the bookshelf when ur done pls"
  tasks:
    - "placing put s | theme=the book | goal=on the bookshelf"
- id: hc-0019
  text: "can u check if the kettle's on"
  tasks:
    - "check_state check s | theme=the kettle | state=on"
  note: "check governs the test; 's is not a second task"
- id: hc-0020
  text: "Is the light in the hallway still on?"
  tasks:
    - "check_state Is s | theme=the light in the hallway | state=on"
- id: hc-0021
  text: "If the milk isn't in the fridge, it's probably on the counter, bring it to me either way."
  tasks:
    - "check_state is c | theme=the milk | location=in the fridge"
    - "check_state 's c | theme=it->the milk | location=on the counter"
    - "bringing bring s | theme=it->the milk | beneficiary=to me"
  note: "hedge in the negative branch is a conditional of its own; 'either way' makes the bring unconditional"
- id: hc-0022
  text: "oh and switch on the fan in the bedroom"
  tasks:
    - "switching switch s | state=on | theme=the fan | location=in the bedroom"
- id: hc-0023
  text: "bring anna her phone, it's on the sofa i think"
  tasks:
    - "bringing bring dp | beneficiary=anna | theme=her phone"
    - "check_state 's c | theme=it->her phone | location=on the sofa"
- id: hc-0024
  text: "go to the bedroom, actually no, go to the bathroom"
  tasks:
    - "motion go@2 s | goal=to the bathroom"
  note: "self-correction: only the corrected request is a task"
- id: hc-0025
  text: "grab the apple off the counter real quick"
  tasks:
    - "taking grab s | theme=the apple | source=off the counter"
