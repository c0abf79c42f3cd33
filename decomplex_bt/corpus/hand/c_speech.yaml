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
    - "check_state 's c | theme=lamp | state=on | location=in the bedroom"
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
- id: hc-0051
  text: "if the front door's open can u shut it? tom's always leaving it open"
  tasks:
    - "check_state 's c | theme=the front door | state=open"
    - "closing shut dp | theme=it->the front door"
  note: "tom's = tom is, but the second sentence is context only"
- id: hc-0052
  text: "Grandma's glasses aren't on her nightstand, could you look for them in the bathroom?"
  tasks:
    - "check_state are c | theme=Grandma's glasses | location=on her nightstand"
    - "searching look dn | theme=them->Grandma's glasses | location=in the bathroom"
  note: "possessive 's inside the theme; aren't makes the search the else branch"
- id: hc-0053
  text: "u there? come to the living room pls"
  tasks:
    - "motion come s | goal=to the living room"
- id: hc-0054
  text: "open the cupboard, take out a mug and put it on the counter, thx"
  tasks:
    - "opening open s | theme=the cupboard"
    - "taking take s | theme=a mug"
    - "placing put s | theme=it->a mug | goal=on the counter"
- id: hc-0055
  text: "If Tom's in the bedroom, don't go in. Otherwise turn off his fan."
  tasks:
    - "check_state 's c | theme=Tom | location=in the bedroom"
    - "switching turn dn | state=off | theme=his fan"
  note: "'don't go in' is no task"
- id: hc-0056
  text: "i'm in the bathroom, bring me a towel"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a towel"
  note: "I'm gives context only"
- id: hc-0057
  text: "is the kettle on? if it isn't, turn it on, if it is, bring me a coffee"
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "check_state is c | theme=it->the kettle"
    - "switching turn dn | theme=it->the kettle | state=on"
    - "check_state is c | theme=it->the kettle"
    - "bringing bring dp | beneficiary=me | theme=a coffee"
  note: "two restatements merge into the question"
- id: hc-0058
  text: "the remote's not on the coffee table? then it's gotta be on the sofa, bring it here"
  tasks:
    - "check_state 's c | theme=the remote | location=on the coffee table"
    - "check_state 's c | theme=it->the remote | location=on the sofa"
    - "bringing bring dp | theme=it->the remote | goal=here"
  note: "question as condition, 'gotta be' hedge"
- id: hc-0059
  text: "shut the fridge, someone's left it open again"
  tasks:
    - "closing shut s | theme=the fridge"
- id: hc-0060
  text: "take the pills out of the cabinet and give them to grandma"
  tasks:
    - "taking take s | theme=the pills | source=out of the cabinet"
    - "bringing give s | theme=them->the pills | beneficiary=to grandma"
- id: hc-0061
  text: "see whether the lamp's on in the bedroom, if it is switch it off, if it isn't don't touch it"
  tasks:
    - "check_state see c | theme=the lamp | state=on | location=in the bedroom"
    - "check_state is c | theme=it->the lamp"
    - "switching switch dp | theme=it->the lamp | state=off"
    - "check_state is c | theme=it->the lamp"
  note: "see governs the test; both restatements merge"
- id: hc-0062
  text: "can you take Anna her book? it's on the bookshelf"
  tasks:
    - "bringing take dp | beneficiary=Anna | theme=her book"
    - "check_state 's c | theme=it->her book | location=on the bookshelf"
  note: "hedge-like location statement in the next sentence"
- id: hc-0063
  text: "go to the hallway and check if the light's off"
  tasks:
    - "motion go s | goal=to the hallway"
    - "check_state check s | theme=the light | state=off"
- id: hc-0064
  text: "bring me my phone, actually nvm, bring me my laptop"
  tasks:
    - "bringing bring@2 s | beneficiary=me | theme=my laptop"
  note: "self-correction: only the corrected request"
- id: hc-0065
  text: "Put the milk back in the fridge if it's still on the table."
  tasks:
    - "placing Put dp | theme=the milk | goal=in the fridge"
    - "check_state 's c | theme=it->the milk | location=on the table"
- id: hc-0066
  text: "you'll probably find my keys on the shoe rack, if they aren't there they're in the bedroom drawer, get them for me"
  tasks:
    - "searching find c | theme=my keys | location=on the shoe rack"
    - "check_state are c | theme=they->my keys | location=there->on the shoe rack"
    - "check_state 're c | theme=they->my keys | location=in the bedroom drawer"
    - "bringing get dp | theme=them->my keys | beneficiary=for me"
- id: hc-0067
  text: "hey, turn the radio on"
  tasks:
    - "switching turn s | theme=the radio | state=on"
- id: hc-0068
  text: "can u open the front door for tom"
  tasks:
    - "opening open s | theme=the front door | beneficiary=for tom"
- id: hc-0069
  text: "if the juice isn't in the fridge look in the cupboard and if it's not there either just bring me water"
  tasks:
    - "check_state is c | theme=the juice | location=in the fridge"
    - "searching look dn | location=in the cupboard"
    - "check_state 's c | theme=it->the juice | location=there->in the cupboard"
    - "bringing bring dn | beneficiary=me | theme=water"
- id: hc-0070
  text: "Close the wardrobe, and the bedroom drawer's open too, close that as well."
  tasks:
    - "closing Close s | theme=the wardrobe"
    - "check_state 's c | theme=the bedroom drawer | state=open"
    - "closing close dp | theme=that->the bedroom drawer"
  note: "a stated state right before its dependent"
- id: hc-0071
  text: "walk over to the desk"
  tasks:
    - "motion walk s | goal=to the desk"
- id: hc-0072
  text: "don't forget to switch the light off in the hallway when u leave"
  tasks:
    - "switching switch s | theme=the light | state=off | location=in the hallway"
- id: hc-0073
  text: "could you find the pen? maybe it's in the kitchen drawer"
  tasks:
    - "searching find dp | theme=the pen"
    - "check_state 's c | theme=it->the pen | location=in the kitchen drawer"
  note: "maybe it's: hedge as condition of the request before it"
- id: hc-0074
  text: "place the notebook on the bedside table pls"
  tasks:
    - "placing place s | theme=the notebook | goal=on the bedside table"
- id: hc-0075
  text: "if there's no coffee on the counter, turn the kettle on and tell me"
  tasks:
    - "check_state 's c | theme=coffee | location=on the counter"
    - "switching turn dn | theme=the kettle | state=on"
  note: "'no coffee' is negation: the dependent is dependent_negative; telling is no task"
- id: hc-0076
  text: "yo robot grab my phone off the sofa"
  tasks:
    - "taking grab s | theme=my phone | source=off the sofa"
- id: hc-0077
  text: "bring Tom his laptop, it's on the desk i think"
  tasks:
    - "bringing bring dp | beneficiary=Tom | theme=his laptop"
    - "check_state 's c | theme=it->his laptop | location=on the desk"
  note: "trailing 'i think' hedge"
- id: hc-0078
  text: "pls look for grandma's pills, they aren't in the cabinet"
  tasks:
    - "searching look s | theme=grandma's pills"
  note: "a negative statement of fact is context, not a condition"
- id: hc-0079
  text: "if the fan's still on in the bedroom switch it off, tom's out"
  tasks:
    - "check_state 's c | theme=the fan | state=on | location=in the bedroom"
    - "switching switch dp | theme=it->the fan | state=off"
  note: "the second 's is context"
- id: hc-0080
  text: "head to the kitchen and open the fridge, then take out the milk"
  tasks:
    - "motion head s | goal=to the kitchen"
    - "opening open s | theme=the fridge"
    - "taking take s | theme=the milk"
- id: hc-0081
  text: "is the bathroom light on? it isn't? ok then nvm"
  tasks:
    - "check_state is s | theme=the bathroom light | state=on"
  note: "the echo question 'it isn't?' is talk, not a restated condition with a branch"
- id: hc-0082
  text: "drop the towel in the bathroom"
  tasks:
    - "placing drop s | theme=the towel | goal=in the bathroom"
- id: hc-0083
  text: "if anna's asleep turn the tv off, if she's not, ask her first lol"
  tasks:
    - "check_state 's c | theme=anna | state=asleep"
    - "switching turn dp | theme=the tv | state=off"
    - "check_state 's c | theme=she->anna"
  note: "restatement with she's not merges; asking is no task"
- id: hc-0084
  text: "Could you bring the apple and the water bottle to me? They're both on the counter."
  tasks:
    - "bringing bring dp | theme=the apple and the water bottle | beneficiary=to me"
    - "check_state 're c | theme=They->the apple and the water bottle | location=on the counter"
- id: hc-0085
  text: "go to the bedroom, open the wardrobe and see if my jacket's in there"
  tasks:
    - "motion go s | goal=to the bedroom"
    - "opening open s | theme=the wardrobe"
    - "check_state see s | theme=my jacket | location=in there"
- id: hc-0086
  text: "switch off the radio, and if the kettle's on switch that off too"
  tasks:
    - "switching switch s | state=off | theme=the radio"
    - "check_state 's c | theme=the kettle | state=on"
    - "switching switch dp | theme=that->the kettle | state=off"
  note: "pro-form that; state word after the theme"
- id: hc-0087
  text: "bring grandma her glasses from the nightstand"
  tasks:
    - "bringing bring s | beneficiary=grandma | theme=her glasses | source=from the nightstand"
- id: hc-0088
  text: "if the red mug's not on my desk it's in the kitchen, bring it here"
  tasks:
    - "check_state 's c | theme=the red mug | location=on my desk"
    - "check_state 's c | theme=it->the red mug | location=in the kitchen"
    - "bringing bring dp | theme=it->the red mug | goal=here"
  note: "mug's not: contracted copula with a separate not; hedge-like assertion in the else branch"
- id: hc-0089
  text: "close the kitchen drawer pls, it's sticking out"
  tasks:
    - "closing close s | theme=the kitchen drawer"
- id: hc-0090
  text: "if u see my keys anywhere put them on the shoe rack"
  tasks:
    - "searching see c | theme=my keys | location=anywhere"
    - "placing put dp | theme=them->my keys | goal=on the shoe rack"
  note: "'if you see' as a search condition"
- id: hc-0091
  text: "turn on the tv for grandma, she's in the living room"
  tasks:
    - "switching turn s | state=on | theme=the tv | beneficiary=for grandma"
  note: "she's gives context"
- id: hc-0092
  text: "Take the book from the shelf in the living room and put it on Anna's bedside table, she's asked for it twice."
  tasks:
    - "taking Take s | theme=the book | source=from the shelf in the living room"
    - "placing put s | theme=it->the book | goal=on Anna's bedside table"
- id: hc-0093
  text: "can u come here and then go back to the hallway"
  tasks:
    - "motion come s | goal=here"
    - "motion go s | goal=to the hallway"
- id: hc-0094
  text: "if the cabinet isn't closed close it and bring the medicine to grandma"
  tasks:
    - "check_state is c | theme=the cabinet | state=closed"
    - "closing close dn | theme=it->the cabinet"
    - "bringing bring dn | theme=the medicine | beneficiary=to grandma"
- id: hc-0095
  text: "open the cupboard"
  tasks:
    - "opening open s | theme=the cupboard"
- id: hc-0096
  text: "the lamp's on and tom's trying to sleep, turn it off would u"
  tasks:
    - "check_state 's c | theme=the lamp | state=on"
    - "switching turn dp | theme=it->the lamp | state=off"
  note: "first 's is the lamp's state, second is context"
- id: hc-0097
  text: "Search the living room for the remote; if it isn't there, it's gotta be in the bedroom, and if you still can't find it, check the sofa."
  tasks:
    - "searching Search c | location=the living room | theme=the remote"
    - "check_state is c | theme=it->the remote | location=there->the living room"
    - "check_state 's c | theme=it->the remote | location=in the bedroom"
    - "searching find c | theme=it->the remote"
    - "searching check dn | location=the sofa"
  note: "the last restated failure merges into the search"
- id: hc-0098
  text: "put my glasses on the nightstand"
  tasks:
    - "placing put s | theme=my glasses | goal=on the nightstand"
- id: hc-0099
  text: "if the wardrobe's closed open it, grab my blue sweater and take it to the bathroom"
  tasks:
    - "check_state 's c | theme=the wardrobe | state=closed"
    - "opening open dp | theme=it->the wardrobe"
    - "taking grab dp | theme=my blue sweater"
    - "bringing take dp | theme=it->my blue sweater | goal=to the bathroom"
  note: "run-on commas keep the chain in the then branch"
- id: hc-0100
  text: "Anna, I mean the robot, go to the kitchen and put the apple in the fridge"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "placing put s | theme=the apple | goal=in the fridge"
  note: "self-correction of the addressee is not a task"
- id: hc-0101
  text: "is grandma's door open? if it isn't, knock and then open it"
  tasks:
    - "check_state is c | theme=grandma's door | state=open"
    - "check_state is c | theme=it->grandma's door"
    - "opening open dn | theme=it->grandma's door"
  note: "restated negative merges; knocking is no task"
- id: hc-0102
  text: "we're out of juice i think, if there isn't any in the fridge take the water bottle to tom"
  tasks:
    - "check_state is c | theme=any | location=in the fridge"
    - "bringing take dn | theme=the water bottle | beneficiary=to tom"
  note: "we're out of: context; there isn't: existential condition with is"
- id: hc-0103
  text: "take the mug off the kitchen table, oh and if there's coffee in it bring it to me"
  tasks:
    - "taking take s | theme=the mug | source=off the kitchen table"
    - "check_state 's c | theme=coffee | location=in it->the mug"
    - "bringing bring dp | theme=it->the mug | beneficiary=to me"
  note: "'oh and' adds a conditional afterthought"
- id: hc-0104
  text: "could ya go check if the front door's locked and if it isn't just close it properly"
  tasks:
    - "motion go s"
    - "check_state check c | theme=the front door | state=locked"
    - "check_state is c | theme=it->the front door"
    - "closing close dn | theme=it->the front door"
  note: "'go check': go is a light verb here; isn't restates and merges"
- id: hc-0105
  text: "grab the pen and the notebook from my desk and leave them on the coffee table for anna"
  tasks:
    - "taking grab s | theme=the pen and the notebook | source=from my desk"
    - "placing leave s | theme=them->the pen and the notebook | goal=on the coffee table | beneficiary=for anna"
- id: hc-0106
  text: "if my phone's ringing on the sofa bring it to me, if it's not ringing don't bother"
  tasks:
    - "check_state 's c | theme=my phone | state=ringing | location=on the sofa"
    - "bringing bring dp | theme=it->my phone | beneficiary=to me"
    - "check_state 's c | theme=it->my phone | state=ringing"
  note: "restatement with a repeated state merges"
- id: hc-0107
  text: "go into the bathroom and see if the towel's dry, if it is bring it to the bedroom"
  tasks:
    - "motion go s | goal=into the bathroom"
    - "check_state see c | theme=the towel | state=dry"
    - "check_state is c | theme=it->the towel"
    - "bringing bring dp | theme=it->the towel | goal=to the bedroom"
- id: hc-0108
  text: "tom, if you're listening robot, turn on the lamp in the bedroom"
  tasks:
    - "switching turn s | state=on | theme=the lamp | location=in the bedroom"
  note: "'if you're listening' is talk, not a condition"
- id: hc-0109
  text: "you'll see the keys on the shoe rack, can u bring them to grandma? if they're not there look in the kitchen drawer"
  tasks:
    - "searching see c | theme=the keys | location=on the shoe rack"
    - "bringing bring dp | theme=them->the keys | beneficiary=to grandma"
    - "check_state 're c | theme=they->the keys | location=there->on the shoe rack"
    - "searching look dn | location=in the kitchen drawer"
- id: hc-0110
  text: "close the fridge and the cupboard, they're both open"
  tasks:
    - "closing close dp | theme=the fridge and the cupboard"
    - "check_state 're c | theme=they->the fridge and the cupboard | state=open"
  note: "a stated state after the request is its condition, as with it's in hc-0065"
- id: hc-0111
  text: "thx for earlier! now can u take grandma's towel to the bathroom and hang it up"
  tasks:
    - "bringing take s | theme=grandma's towel | goal=to the bathroom"
  note: "hanging up is not a task type"
- id: hc-0112
  text: "if anna's phone isn't charging on the desk, find it and put it on the bedside table"
  tasks:
    - "check_state is c | theme=anna's phone | state=charging | location=on the desk"
    - "searching find dn | theme=it->anna's phone"
    - "placing put dn | theme=it->anna's phone | goal=on the bedside table"
- id: hc-0113
  text: "Don't open the fridge yet. Actually, go ahead, open the fridge and take out the juice."
  tasks:
    - "opening open@2 s | theme=the fridge"
    - "taking take s | theme=the juice"
  note: "self-correction: the prohibition is withdrawn; only the second open is a task"
- id: hc-0114
  text: "the kettle's boiling, switch it off when it's done and bring tom a cup of tea"
  tasks:
    - "check_state 's c | theme=the kettle | state=boiling"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "bringing bring dp | beneficiary=tom | theme=a cup of tea"
  note: "'when it's done' is a time clause, not a second condition task"
- id: hc-0115
  text: "can u check whether the milk's gone off, it smells weird"
  tasks:
    - "check_state check s | theme=the milk | state=off"
  note: "milk's = milk has; check governs the test; gone off = spoiled"
