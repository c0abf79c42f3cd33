# Hand-written corpus A, part 6: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0281
  text: "Should the front door be open, close it and switch on the hallway light."
  tasks:
    - "check_state be c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
    - "switching switch dp | state=on | theme=the hallway light"
  note: "inverted conditional with should"
- id: ha-0282
  text: "Do you think you could pop into the kitchen and grab me an apple? Only if there's one on the counter though."
  tasks:
    - "motion pop dp | goal=into the kitchen"
    - "bringing grab dp | beneficiary=me | theme=an apple"
    - "check_state 's c | theme=one->an apple | location=on the counter"
  note: "only if in a trailing sentence"
- id: ha-0283
  text: "Quick favour: nip to the bathroom, get the towel off the shelf and hand it to Luis, he just got out of the shower."
  tasks:
    - "motion nip s | goal=to the bathroom"
    - "taking get s | theme=the towel | source=off the shelf"
    - "bringing hand s | theme=it->the towel | beneficiary=to Luis"
- id: ha-0284
  text: "If it turns out the fridge is empty, close it and come back; otherwise bring me the juice."
  tasks:
    - "check_state is c | theme=the fridge | state=empty"
    - "closing close dp | theme=it->the fridge"
    - "motion come dp"
    - "bringing bring dn | beneficiary=me | theme=the juice"
  note: "turns out is not the test; the copula is"
- id: ha-0285
  text: "Could you have a look for my keys in the hallway? If you spot them, put them on the shoe rack. If not, try the kitchen."
  tasks:
    - "searching look c | theme=my keys | location=in the hallway"
    - "searching spot c | theme=them->my keys"
    - "placing put dp | theme=them->my keys | goal=on the shoe rack"
    - "searching try dn | location=the kitchen"
  note: "have a look for; spot merges into look"
- id: ha-0286
  text: "Return to the living room and turn up the heating, it's freezing."
  tasks:
    - "motion Return s | goal=to the living room"
    - "switching turn s | state=up | theme=the heating"
- id: ha-0287
  text: "Be a dear and carry these plates to the kitchen, then come straight back."
  tasks:
    - "bringing carry s | theme=these plates | goal=to the kitchen"
    - "motion come s | direction=straight back"
- id: ha-0288
  text: "If the kettle happens to be on, switch it off before you leave the kitchen."
  tasks:
    - "check_state be c | theme=the kettle | state=on"
    - "switching switch dp | theme=it->the kettle | state=off"
  note: "happens to be: the copula is the lexical unit"
- id: ha-0289
  text: "I'm not sure if Anna took her pills. Check the medicine cabinet, and if the pills are still there, bring them to her."
  tasks:
    - "searching Check s | location=the medicine cabinet"
    - "check_state are c | theme=the pills | location=there->the medicine cabinet"
    - "bringing bring dp | theme=them->the pills | beneficiary=to her"
  note: "check a place is searching; the location test carries the branch"
- id: ha-0290
  text: "In the event that the power goes out, switch on the radio and open the blinds."
  tasks:
    - "check_state goes c | theme=the power | state=out"
    - "switching switch dp | state=on | theme=the radio"
    - "opening open dp | theme=the blinds"
- id: ha-0291
  text: "Swing by the bedroom on your way and close the wardrobe, then meet me in the hallway."
  tasks:
    - "motion Swing s | goal=by the bedroom"
    - "closing close s | theme=the wardrobe"
    - "motion meet s | goal=in the hallway"
- id: ha-0292
  text: "Not that mug, the red one. Bring the red mug from the desk to the kitchen, and leave the other one where it is."
  tasks:
    - "bringing Bring s | theme=the red mug | source=from the desk | goal=to the kitchen"
  note: "correction; leave where it is is no action"
- id: ha-0293
  text: "Bring me the juice only if it is cold. If it's warm, put it in the fridge instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the juice"
    - "check_state is c | theme=it->the juice | state=cold"
    - "check_state 's c | theme=it->the juice | state=warm"
    - "placing put dp | theme=it->the juice | goal=in the fridge"
- id: ha-0294
  text: "Mind grabbing my laptop from the bedroom? I think it's on the desk, but it could be on the bed too."
  tasks:
    - "bringing grabbing dp | theme=my laptop | source=from the bedroom"
    - "check_state 's c | theme=it->my laptop | location=on the desk"
    - "check_state be c | theme=it->my laptop | location=on the bed"
- id: ha-0295
  text: "Please check whether the bathroom window is closed, and if it's open, shut it; after that put a fresh towel on the shelf."
  tasks:
    - "check_state check s | theme=the bathroom window | state=closed"
    - "check_state 's c | theme=it->the bathroom window | state=open"
    - "closing shut dp | theme=it->the bathroom window"
    - "placing put s | theme=a fresh towel | goal=on the shelf"
  note: "the restated test has a different state and carries the branch"
- id: ha-0296
  text: "go upstairs and see if the kids are asleep. if they are, switch off their light, if they are not, tell them it's bedtime"
  tasks:
    - "motion go s | direction=upstairs"
    - "check_state see c | theme=the kids | state=asleep"
    - "check_state are@2 c | theme=they->the kids"
    - "switching switch dp | state=off | theme=their light"
    - "check_state are c | theme=they->the kids"
  note: "the negative branch is not a robot task"
- id: ha-0297
  text: "Can I ask you to fetch the newspaper from the front door? If it's wet, leave it on the counter to dry, otherwise put it on the kitchen table for dad."
  tasks:
    - "bringing fetch s | theme=the newspaper | source=from the front door"
    - "check_state 's c | theme=it->the newspaper | state=wet"
    - "placing leave dp | theme=it->the newspaper | goal=on the counter"
    - "placing put dn | theme=it->the newspaper | goal=on the kitchen table | beneficiary=for dad"
- id: ha-0298
  text: "Walk over to the sofa and pick up the cushions off the floor, and while you're there, look for the remote under them."
  tasks:
    - "motion Walk s | goal=to the sofa"
    - "taking pick s | theme=the cushions | source=off the floor"
    - "searching look s | theme=the remote | location=under them"
- id: ha-0299
  text: "If grandma is asleep, switch off the tv quietly. If she's awake, bring her a cup of tea instead. Either way close the bedroom door."
  tasks:
    - "check_state is c | theme=grandma | state=asleep"
    - "switching switch dp | state=off | theme=the tv | manner=quietly"
    - "check_state 's c | theme=she->grandma | state=awake"
    - "bringing bring dp | beneficiary=her->grandma | theme=a cup of tea"
    - "closing close s | theme=the bedroom door"
- id: ha-0300
  text: "Take the kettle off the counter, fill it, put it back and switch it on. Then get two mugs from the cupboard."
  tasks:
    - "taking Take s | theme=the kettle | source=off the counter"
    - "placing put s | theme=it->the kettle"
    - "switching switch s | theme=it->the kettle | state=on"
    - "taking get s | theme=two mugs | source=from the cupboard"
  note: "filling is not a task type"
- id: ha-0301
  text: "ok so first turn off the tv then go to the kitchen and put the milk back in the fridge and close it properly this time"
  tasks:
    - "switching turn s | state=off | theme=the tv"
    - "motion go s | goal=to the kitchen"
    - "placing put s | theme=the milk | goal=in the fridge"
    - "closing close s | theme=it"
  note: "run-on with no punctuation"
- id: ha-0302
  text: "Priya's looking for her notebook, could you find it for her? It's probably on the bookshelf or the coffee table."
  tasks:
    - "searching find dp | theme=it | beneficiary=for her"
    - "check_state 's c | theme=It | location=on the bookshelf or the coffee table"
  note: "hedge after the request"
- id: ha-0303
  text: "If the lights in the bedroom are on, switch them off, if the lights in the hallway are off, switch them on."
  tasks:
    - "check_state are c | theme=the lights in the bedroom | state=on"
    - "switching switch dp | theme=them->the lights in the bedroom | state=off"
    - "check_state are c | theme=the lights in the hallway | state=off"
    - "switching switch dp | theme=them->the lights in the hallway | state=on"
  note: "two independent conditionals in one sentence"
- id: ha-0304
  text: "Could you bring grandma her glasses and her book, and if she wants tea, switch the kettle on?"
  tasks:
    - "bringing bring s | beneficiary=grandma | theme=her glasses and her book"
    - "switching switch s | theme=the kettle | state=on"
  note: "wanting is not a robot test"
- id: ha-0305
  text: "Look in the fridge. Is there any juice? If there is, pour a glass and bring it to Tom. If not, bring him milk."
  tasks:
    - "searching Look s | location=in the fridge"
    - "check_state Is c | theme=any juice"
    - "check_state is c"
    - "bringing bring dp | theme=it | beneficiary=to Tom"
    - "bringing bring dn | beneficiary=him | theme=milk"
- id: ha-0306
  text: "i think i left my glasses in the bathroom, can u check there and bring them if they're there"
  tasks:
    - "searching check s | location=there"
    - "bringing bring dp | theme=them"
    - "check_state 're c | theme=they | location=there@2"
  note: "I left X is context; the condition follows its dependent"
- id: ha-0307
  text: "Please go to the hallway and see whether the front door is locked. If it is not locked, close it properly and then come back."
  tasks:
    - "motion go s | goal=to the hallway"
    - "check_state see c | theme=the front door | state=locked"
    - "check_state is@2 c | theme=it->the front door | state=locked"
    - "closing close dn | theme=it->the front door"
    - "motion come dn"
  note: "restated negative test merges into the see test"
- id: ha-0308
  text: "Anna needs the scissors, they should be in the kitchen drawer. Would you bring them to her, and put them back afterwards?"
  tasks:
    - "check_state be c | theme=they | location=in the kitchen drawer"
    - "bringing bring dp | theme=them | beneficiary=to her"
    - "placing put dp | theme=them@2"
- id: ha-0309
  text: "Close the fridge if it is open. Turn off the kettle if it is on. Then check if the cupboard is closed."
  tasks:
    - "closing Close dp | theme=the fridge"
    - "check_state is c | theme=it->the fridge | state=open"
    - "switching Turn dp | state=off | theme=the kettle"
    - "check_state is c | theme=it->the kettle | state=on"
    - "check_state check s | theme=the cupboard | state=closed"
  note: "two conditions each after its dependent, then a test with no dependents"
- id: ha-0310
  text: "When you find the red mug, take it to the kitchen and put it in the sink. If you can't find it, bring me any clean cup."
  tasks:
    - "searching find c | theme=the red mug"
    - "bringing take dp | theme=it->the red mug | goal=to the kitchen"
    - "placing put dp | theme=it->the red mug | goal=in the sink"
    - "searching find c | theme=it->the red mug"
    - "bringing bring dn | beneficiary=me | theme=any clean cup"
