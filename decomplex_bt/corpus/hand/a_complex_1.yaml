# Hand-written corpus A, part 1: complex instructions in everyday wording.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: ha-0001
  text: "Could you go to the kitchen, grab the milk and bring it to me?"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "taking grab s | theme=the milk"
    - "bringing bring s | theme=it->the milk | beneficiary=to me"
  note: "plain sequence, polite question"
- id: ha-0002
  text: "bring me the remote if it's on the sofa"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=the remote"
    - "check_state 's c | theme=it->the remote | location=on the sofa"
  note: "dependent before its condition, lower case, no punctuation"
- id: ha-0003
  text: "My glasses should be on the nightstand, can you bring them to me please"
  tasks:
    - "check_state be c | theme=My glasses | location=on the nightstand"
    - "bringing bring dp | theme=them->My glasses | beneficiary=to me"
  note: "hedged statement as condition"
- id: ha-0004
  text: "The milk is in the fridge. Bring it to me."
  tasks:
    - "bringing Bring s | theme=it | beneficiary=to me"
  note: "plain statement of fact is context only"
- id: ha-0005
  text: "Check whether the kettle is on. If it is, switch it off."
  tasks:
    - "check_state Check c | theme=the kettle | state=on"
    - "check_state is@2 c | theme=it->the kettle"
    - "switching switch dp | theme=it->the kettle | state=off"
  note: "implicit dependency across sentences, restated condition merges"
- id: ha-0006
  text: "If you find my phone on the sofa bring it to me; if you can't find it there, look in the bedroom."
  tasks:
    - "searching find c | theme=my phone | location=on the sofa"
    - "bringing bring dp | theme=it->my phone | beneficiary=to me"
    - "searching find c | theme=it->my phone | location=there->on the sofa"
    - "searching look dn | location=in the bedroom"
  note: "restated negative condition merges"
- id: ha-0007
  text: "I think the keys are on the shoe rack, could you get them for me?"
  tasks:
    - "check_state are c | theme=the keys | location=on the shoe rack"
    - "bringing get dp | theme=them->the keys | beneficiary=for me"
  note: "hedged statement with I think"
- id: ha-0008
  text: "The iron might still be on. Can you turn it off if it is?"
  tasks:
    - "check_state be c | theme=The iron | state=on"
    - "switching turn dp | theme=it->The iron | state=off"
    - "check_state is c | theme=it->The iron"
  note: "hedged statement; trailing restated condition merges"
- id: ha-0009
  text: "Would you mind turning off the tv in the living room and then heading to the bedroom to switch on the lamp?"
  tasks:
    - "switching turning s | state=off | theme=the tv | location=in the living room"
    - "motion heading s | goal=to the bedroom"
    - "switching switch s | state=on | theme=the lamp"
  note: "would you mind, and then"
- id: ha-0010
  text: "first go to the hallway and get my keys off the shoe rack, then come back here"
  tasks:
    - "motion go s | goal=to the hallway"
    - "taking get s | theme=my keys | source=off the shoe rack"
    - "motion come s | goal=here"
  note: "first ... then, get without beneficiary is taking"
- id: ha-0011
  text: "Look for a pen on the desk. If you can't find one there, check the kitchen drawer."
  tasks:
    - "searching Look c | theme=a pen | location=on the desk"
    - "searching find c | theme=one->a pen | location=there->on the desk"
    - "searching check dn | location=the kitchen drawer"
  note: "restated existential condition, negative branch"
- id: ha-0012
  text: "if the coffee is still hot bring me a cup, otherwise just get me some juice from the fridge"
  tasks:
    - "check_state is c | theme=the coffee | state=hot"
    - "bringing bring dp | beneficiary=me | theme=a cup"
    - "bringing get dn | beneficiary=me | theme=some juice | source=from the fridge"
  note: "both branches with otherwise"
- id: ha-0013
  text: "Can you please take the towel from the bathroom shelf and give it to Anna"
  tasks:
    - "taking take s | theme=the towel | source=from the bathroom shelf"
    - "bringing give s | theme=it->the towel | beneficiary=to Anna"
- id: ha-0014
  text: "Tom left his laptop on the desk. Could you bring it to him in the living room?"
  tasks:
    - "bringing bring s | theme=it | beneficiary=to him | goal=in the living room"
  note: "first sentence is context only"
- id: ha-0015
  text: "When you get a chance, close the fridge, it's been open all morning, and then switch the radio off."
  tasks:
    - "closing close s | theme=the fridge"
    - "switching switch s | theme=the radio | state=off"
  note: "politeness clause and context clause carry no task"
- id: ha-0016
  text: "Open the wardrobe and look for my blue scarf. If you can't find it in there, check the bedroom drawer, and if that fails just come back and tell me."
  tasks:
    - "opening Open s | theme=the wardrobe"
    - "searching look c | theme=my blue scarf"
    - "searching find c | theme=it->my blue scarf | location=in there"
    - "searching check dn | location=the bedroom drawer"
    - "motion come dn"
  note: "and if that fails; restated find merges into the look"
- id: ha-0017
  text: "Turn on the fan unless the window is already open."
  tasks:
    - "switching Turn dn | state=on | theme=the fan"
    - "check_state is c | theme=the window | state=open"
  note: "unless"
- id: ha-0018
  text: "grandma needs her pills, they're probably in the medicine cabinet in the bathroom. Would you fetch them for her?"
  tasks:
    - "check_state 're c | theme=they | location=in the medicine cabinet"
    - "bringing fetch dp | theme=them | beneficiary=for her"
  note: "hedged with probably, implicit dependency across sentences"
- id: ha-0019
  text: "Head to the kitchen. If the kettle is on, turn it off. Then bring me an apple from the counter."
  tasks:
    - "motion Head s | goal=to the kitchen"
    - "check_state is c | theme=the kettle | state=on"
    - "switching turn dp | theme=it->the kettle | state=off"
    - "bringing bring s | beneficiary=me | theme=an apple | source=from the counter"
  note: "condition followed by a further sequential task"
- id: ha-0020
  text: "In case the front door is open, shut it and switch on the hallway light."
  tasks:
    - "check_state is c | theme=the front door | state=open"
    - "closing shut dp | theme=it->the front door"
    - "switching switch dp | state=on | theme=the hallway light"
  note: "in case, two dependents"
- id: ha-0021
  text: "Could you find the remote for me? It might be under the couch cushions. Bring it here when you have it."
  tasks:
    - "searching find s | theme=the remote | beneficiary=for me"
    - "check_state be c | theme=It->the remote | location=under the couch cushions"
    - "bringing Bring dp | theme=it->the remote | goal=here"
  note: "hedge after the search"
- id: ha-0022
  text: "Is the tv still on? If so switch it off please, I'm going to bed."
  tasks:
    - "check_state Is c | theme=the tv | state=on"
    - "switching switch dp | theme=it->the tv | state=off"
  note: "question as condition, bare if so"
- id: ha-0023
  text: "pick up the book from the bookshelf, put it on the coffee table and then turn on the lamp"
  tasks:
    - "taking pick s | theme=the book | source=from the bookshelf"
    - "placing put s | theme=it->the book | goal=on the coffee table"
    - "switching turn s | state=on | theme=the lamp"
- id: ha-0024
  text: "As long as the juice is cold, bring a glass to Priya, else get her a bottle of water."
  tasks:
    - "check_state is c | theme=the juice | state=cold"
    - "bringing bring dp | theme=a glass | beneficiary=to Priya"
    - "bringing get dn | beneficiary=her | theme=a bottle of water"
  note: "as long as, else"
- id: ha-0025
  text: "Provided that the bathroom light is off, go in, open the cabinet and take out the pills."
  tasks:
    - "check_state is c | theme=the bathroom light | state=off"
    - "motion go dp"
    - "opening open dp | theme=the cabinet"
    - "taking take dp | theme=the pills"
  note: "provided that"
- id: ha-0026
  text: "Go to the bedroom, see if the fan is running, and if it is stop it."
  tasks:
    - "motion Go s | goal=to the bedroom"
    - "check_state see c | theme=the fan | state=running"
    - "check_state is@2 c | theme=it->the fan"
    - "switching stop dp | theme=it->the fan"
- id: ha-0027
  text: "I need you to look for my keys on the shoe rack, and if they are not there, search the kitchen table."
  tasks:
    - "searching look s | theme=my keys | location=on the shoe rack"
    - "check_state are c | theme=they->my keys | location=there->on the shoe rack"
    - "searching search dn | location=the kitchen table"
  note: "the location test carries the branch; the search itself has no dependents"
- id: ha-0028
  text: "Assuming the laptop is on the desk, bring it to me. After that switch on the lamp."
  tasks:
    - "check_state is c | theme=the laptop | location=on the desk"
    - "bringing bring dp | theme=it->the laptop | beneficiary=to me"
    - "switching switch s | state=on | theme=the lamp"
  note: "assuming; a sequential task after the conditional"
- id: ha-0029
  text: "dad wants the newspaper, its on the kitchen table, hand it to him and after that close the front door"
  tasks:
    - "bringing hand s | theme=it | beneficiary=to him"
    - "closing close s | theme=the front door"
  note: "run-on, typo its, context clause carries no task"
- id: ha-0030
  text: "If the fridge is open close it, if it's closed then open it and take out the milk."
  tasks:
    - "check_state is c | theme=the fridge | state=open"
    - "closing close dp | theme=it->the fridge"
    - "check_state 's c | theme=it->the fridge | state=closed"
    - "opening open dp | theme=it->the fridge"
    - "taking take dp | theme=the milk"
  note: "two different conditions on the same object (state differs, no merge)"
- id: ha-0031
  text: "Move to the living room and turn left, the bookshelf is right there. Get me the book from the top shelf."
  tasks:
    - "motion Move s | goal=to the living room"
    - "motion turn s | direction=left"
    - "bringing Get s | beneficiary=me | theme=the book | source=from the top shelf"
  note: "context clause in the middle"
- id: ha-0032
  text: "Would you check if there is any milk left in the fridge? If there is, bring me a glass, if not, get me some juice instead."
  tasks:
    - "check_state check c | theme=any milk | location=in the fridge"
    - "check_state is@2 c"
    - "bringing bring dp | beneficiary=me | theme=a glass"
    - "bringing get dn | beneficiary=me | theme=some juice"
  note: "restated conditions without arguments merge into the check"
- id: ha-0033
  text: "Please walk over to the desk, pick up the notebook and the pen and carry them to the kitchen table."
  tasks:
    - "motion walk s | goal=to the desk"
    - "taking pick s | theme=the notebook and the pen"
    - "bringing carry s | theme=them->the notebook and the pen | goal=to the kitchen table"
- id: ha-0034
  text: "Search the living room for the tv remote, and if you can't find it, look on the bookshelf. Once you have it, give it to the kids."
  tasks:
    - "searching Search c | location=the living room | theme=the tv remote"
    - "searching find c | theme=it->the tv remote"
    - "searching look dn | location=on the bookshelf"
    - "bringing give dp | theme=it->the tv remote | beneficiary=to the kids"
  note: "negative branch, then the dependent positive in next sentence"
- id: ha-0035
  text: "Hey, can you switch the radio on in the kitchen, then drive to the garage and open the garage door"
  tasks:
    - "switching switch s | theme=the radio | state=on | location=in the kitchen"
    - "motion drive s | goal=to the garage"
    - "opening open s | theme=the garage door"
  note: "noise at the start, garage outside the apartment vocabulary"
- id: ha-0036
  text: "The water bottle might be on the counter, if it's not there grab one out of the fridge. Then bring it to mom in the living room."
  tasks:
    - "check_state be c | theme=The water bottle | location=on the counter"
    - "check_state 's c | theme=it->The water bottle | location=there->on the counter"
    - "taking grab dn | theme=one->The water bottle | source=out of the fridge"
    - "bringing bring s | theme=it->The water bottle | beneficiary=to mom | goal=in the living room"
  note: "hedge with restated negative condition, then a sequential task"
- id: ha-0037
  text: "Please check the bedside table for my glasses. If you find them, bring them here; if not, look in the bathroom."
  tasks:
    - "searching check c | location=the bedside table | theme=my glasses"
    - "searching find c | theme=them->my glasses"
    - "bringing bring dp | theme=them->my glasses | goal=here"
    - "searching look dn | location=in the bathroom"
  note: "check for = searching; if not"
- id: ha-0038
  text: "go get the red mug from the desk put it in the kitchen and then come here"
  tasks:
    - "motion go s"
    - "taking get s | theme=the red mug | source=from the desk"
    - "placing put s | theme=it->the red mug | goal=in the kitchen"
    - "motion come s | goal=here"
  note: "no punctuation at all; go get"
- id: ha-0039
  text: "If you see Tom's phone lying around, take it to him, he is in the bedroom."
  tasks:
    - "searching see c | theme=Tom's phone"
    - "bringing take dp | theme=it->Tom's phone | beneficiary=to him"
  note: "see = find; take to a person is bringing; trailing context"
- id: ha-0040
  text: "Set the mug down on the kitchen table, then switch off the kettle and close the cupboard."
  tasks:
    - "placing Set s | theme=the mug | goal=on the kitchen table"
    - "switching switch s | state=off | theme=the kettle"
    - "closing close s | theme=the cupboard"
