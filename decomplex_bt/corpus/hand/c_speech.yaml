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
  text: "If the milk isn't in the fridge, look on the counter, it's usually there."
  tasks:
    - "check_state is c | theme=the milk | location=in the fridge"
    - "searching look dn | location=on the counter"
  note: "isn't at the copula; the closing remark is context"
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
- id: hc-0026
  text: "ugh tom's left the light on in the hallway again, turn the hallway light off pls"
  tasks:
    - "switching turn s | theme=the hallway light | state=off"
  note: "the first clause is context (tom's = tom has, not a copula), no task"
- id: hc-0027
  text: "if the coffee's hot bring me a cup, if it isn't switch the kettle on"
  tasks:
    - "check_state 's c | theme=the coffee | state=hot"
    - "bringing bring dp | beneficiary=me | theme=a cup"
    - "check_state is c | theme=it->the coffee"
    - "switching switch dn | theme=the kettle | state=on"
  note: "restated negative condition merges"
- id: hc-0028
  text: "my notebook should be on the desk, bring it pls"
  tasks:
    - "check_state be c | theme=my notebook | location=on the desk"
    - "bringing bring dp | theme=it->my notebook"
  note: "'should be' hedge"
- id: hc-0029
  text: "Go to the kitchen, grab the juice from the fridge and bring it to grandma."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "taking grab s | theme=the juice | source=from the fridge"
    - "bringing bring s | theme=it->the juice | beneficiary=to grandma"
- id: hc-0030
  text: "look for my keys on the shoe rack, if u can't find them they're prob on the desk, bring them"
  tasks:
    - "searching look c | theme=my keys | location=on the shoe rack"
    - "searching find c | theme=them->my keys"
    - "check_state 're c | theme=they->my keys | location=on the desk"
    - "bringing bring dp | theme=them->my keys"
  note: "restated failure merges; hedge with they're in the else branch"
- id: hc-0031
  text: "Open the fridge and check if there's any milk left."
  tasks:
    - "opening Open s | theme=the fridge"
    - "check_state check s | theme=any milk"
- id: hc-0032
  text: "if the bedroom drawer's open, shut it, and also turn off the fan"
  tasks:
    - "check_state 's c | theme=the bedroom drawer | state=open"
    - "closing shut dp | theme=it->the bedroom drawer"
    - "switching turn s | state=off | theme=the fan"
  note: "'and also' starts an unconditional task"
- id: hc-0033
  text: "can you see if anna's in the living room? if she is, bring her the remote"
  tasks:
    - "check_state see c | theme=anna | location=in the living room"
    - "check_state is c | theme=she->anna"
    - "bringing bring dp | beneficiary=her->anna | theme=the remote"
  note: "restated positive condition 'if she is' merges into the see check"
- id: hc-0034
  text: "Turn the radio on if it isn't already."
  tasks:
    - "switching Turn dn | theme=the radio | state=on"
    - "check_state is c | theme=it->the radio"
  note: "the condition after its dependent; 'on' is understood"
- id: hc-0035
  text: "bring me a towel from the bathroom, oh and the pills too"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a towel | source=from the bathroom"
  note: "elided second object is not a task of its own"
- id: hc-0036
  text: "lamp's still on in the bedroom i think, could u switch it off"
  tasks:
    - "check_state 's c | theme=lamp | state=on"
    - "switching switch dp | theme=it->lamp | state=off"
  note: "dropped determiner, chat style"
- id: hc-0037
  text: "Take the laptop off the desk and put it on the coffee table, it's for Tom."
  tasks:
    - "taking Take s | theme=the laptop | source=off the desk"
    - "placing put s | theme=it->the laptop | goal=on the coffee table"
- id: hc-0038
  text: "if grandma's asleep don't turn on the tv, otherwise put the tv on for her"
  tasks:
    - "check_state 's c | theme=grandma | state=asleep"
    - "switching put dn | theme=the tv | state=on | beneficiary=for her->grandma"
  note: "'don't turn on' is not a task; the request is the else branch"
- id: hc-0039
  text: "come here for a sec"
  tasks:
    - "motion come s | goal=here"
- id: hc-0040
  text: "search the wardrobe for my glasses pls, if they aren't there try the nightstand"
  tasks:
    - "searching search c | location=the wardrobe | theme=my glasses"
    - "check_state are c | theme=they->my glasses | location=there->the wardrobe"
    - "searching try dn | location=the nightstand"
- id: hc-0041
  text: "the bottle's empty i think, bring me the juice instead"
  tasks:
    - "check_state 's c | theme=the bottle | state=empty"
    - "bringing bring dp | beneficiary=me | theme=the juice"
  note: "hedge with i think after the contracted copula"
- id: hc-0042
  text: "Can you close the front door? It's freezing in here."
  tasks:
    - "closing close s | theme=the front door"
- id: hc-0043
  text: "pick up the mug from the kitchen table"
  tasks:
    - "taking pick s | theme=the mug | source=from the kitchen table"
- id: hc-0044
  text: "if you're in the kitchen anyway, bring me an apple"
  tasks:
    - "check_state 're c | theme=you | location=in the kitchen"
    - "bringing bring dp | beneficiary=me | theme=an apple"
- id: hc-0045
  text: "check the cabinet for my medicine, if it's not there it's probably in the kitchen drawer, bring it to me"
  tasks:
    - "searching check c | location=the cabinet | theme=my medicine"
    - "check_state 's c | theme=it->my medicine | location=there->the cabinet"
    - "check_state 's c | theme=it->my medicine | location=in the kitchen drawer"
    - "bringing bring dp | theme=it->my medicine | beneficiary=to me"
  note: "it's twice: the restated negative condition and a hedge"
- id: hc-0046
  text: "turn the kettle on, i'll be down in 5"
  tasks:
    - "switching turn s | theme=the kettle | state=on"
- id: hc-0047
  text: "move to the hallway"
  tasks:
    - "motion move s | goal=to the hallway"
- id: hc-0048
  text: "bring the red mug from my desk to the kitchen, it's the one with the chip"
  tasks:
    - "bringing bring s | theme=the red mug | source=from my desk | goal=to the kitchen"
- id: hc-0049
  text: "if the tv isn't on, switch it on and leave the remote on the sofa for Anna"
  tasks:
    - "check_state is c | theme=the tv | state=on"
    - "switching switch dn | theme=it->the tv | state=on@2"
    - "placing leave dn | theme=the remote | goal=on the sofa | beneficiary=for Anna"
- id: hc-0050
  text: "look in the fridge for the juice"
  tasks:
    - "searching look s | location=in the fridge | theme=the juice"
