- id: hs-0001
  text: "can you bring me the remote from the living room"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the remote | source=from the living room"
  note: "world=apartment; style=typed"
- id: hs-0002
  text: "um hey robot could you uh go grab the parcel from reception and bring it to my desk"
  tasks:
    - "motion go s"
    - "taking grab s | theme=the parcel | source=from reception"
    - "bringing bring s | theme=it->the parcel | goal=to my desk"
  note: "world=office; style=asr; 'go grab': go is a motion of its own; grab with no one served is taking"
- id: hs-0003
  text: "lamp off"
  tasks:
    - "switching off s | theme=lamp | state=off"
  note: "world=apartment; style=typed; open case: verbless command; the state word is the only task-evoking token, so it is the lexical unit and also the state argument (the robot needs the target state)"
- id: hs-0004
  text: "plese brng grandma her glasses, i think theyre on the bedside table"
  tasks:
    - "bringing brng s | beneficiary=grandma | theme=her glasses"
  note: "world=apartment; style=typed; typos plese/brng; open case: 'i think theyre on the bedside table' is a hedge (conditional check_state) by the conventions, but spaCy splits 'theyre' into they|re and the markup cannot place a lexical unit inside a written word, so the hedge is left out and the bring is sequential"
- id: hs-0005
  text: "Check if the projector in the meeting room is still on. If it is, switch it off. If it isn't, just leave it."
  tasks:
    - "check_state Check c | theme=the projector in the meeting room | state=on"
    - "check_state is@2 c | theme=it->the projector in the meeting room"
    - "switching switch dp | theme=it->the projector in the meeting room | state=off"
    - "check_state is c | theme=it->the projector in the meeting room"
  note: "world=office; style=typed; both restatements merge; 'just leave it' is no task, so the else branch is empty"
- id: hs-0006
  text: "hey buddy can you like go out to the garage and uh see if my bike helmet is hanging on the hook"
  tasks:
    - "motion go s | goal=to the garage"
    - "check_state see s | theme=my bike helmet | location=on the hook"
  note: "world=other; style=asr; a check with nothing depending on it: sequential; 'is hanging on the hook' tests a location (posture verb, no state argument)"
- id: hs-0007
  text: "so um i spilled juice all over the counter earlier could you get me a towel from the bathroom"
  tasks:
    - "bringing get s | beneficiary=me | theme=a towel | source=from the bathroom"
  note: "world=apartment; style=asr; the spill is context"
- id: hs-0008
  text: "swing by the print room and pick up the report from the printer tray, then drop it off on maria's desk"
  tasks:
    - "motion swing s | goal=by the print room"
    - "taking pick s | theme=the report | source=from the printer tray"
    - "placing drop s | theme=it->the report | goal=on maria's desk"
  note: "world=office; style=typed"
- id: hs-0009
  text: "open the fridge"
  tasks:
    - "opening open s | theme=the fridge"
  note: "world=apartment; style=typed"
- id: hs-0010
  text: "robot turn the coffee machine on"
  tasks:
    - "switching turn s | theme=the coffee machine | state=on"
  note: "world=office; style=asr"
- id: hs-0011
  text: "is the kettle on? if so kill it, i'm heading out"
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "switching kill dp | theme=it->the kettle"
  note: "world=apartment; style=typed; question as condition, bare 'if so'; 'kill it' switches off with no state word (as 'Kill the lights'); 'i'm heading out' is context"
- id: hs-0012
  text: "pls close the garrage door and flip on the porch light thx"
  tasks:
    - "closing close s | theme=the garrage door"
    - "switching flip s | state=on | theme=the porch light"
  note: "world=other; style=typed"
- id: hs-0013
  text: "uh where are my keys can you look for them i think i left them in the hallway maybe on the shoe rack"
  tasks:
    - "searching look s | theme=them"
  note: "world=apartment; style=asr; 'where are my keys' is a wh-question answered by the request that follows: no task; 'i think i left them ...' is what the speaker did: context; 'them' names the keys of the question, which is no argument, so no co-reference"
- id: hs-0014
  text: "I'm in a rush - grab my laptop from the open space and meet me at reception"
  tasks:
    - "taking grab s | theme=my laptop | source=from the open space"
    - "motion meet s | goal=at reception"
  note: "world=office; style=typed"
- id: hs-0015
  text: "Would you be so kind as to fetch a bottle of water from the kitchen and bring it to Grandma in the living room? She's been asking for one for a while now, and also, if you happen to see her glasses on the way, please bring those along too."
  tasks:
    - "bringing fetch s | theme=a bottle of water | source=from the kitchen"
    - "bringing bring s | theme=it->a bottle of water | beneficiary=to Grandma | goal=in the living room"
    - "searching see c | theme=her glasses"
    - "bringing bring dp | theme=those->her glasses"
  note: "world=apartment; style=typed; fetch is bringing (docs/annotation.md); 'She's been asking ...' is context; 'if you happen to see' is a search condition"
- id: hs-0016
  text: "please you go to office b and take the charger from li desk, give to me"
  tasks:
    - "motion go s | goal=to office b"
    - "taking take s | theme=the charger | source=from li desk"
    - "bringing give s | beneficiary=to me"
  note: "world=office; style=typed; non-native wording; 'give to me' has no theme word"
- id: hs-0017
  text: "back up a bit you're in the way"
  tasks:
    - "motion back s | direction=up"
  note: "world=apartment; style=asr; relative motion: direction=up (the particle of 'back up', kept out of the lexical unit and marked as direction like 'around' in 'Turn around' or 'down' in 'come back down', hd-0051); the amount 'a bit' is left out (ha-0211); the reason is context"
- id: hs-0018
  text: "the dog needs to go out, grab his leash from the hook by the back door and bring it to me"
  tasks:
    - "taking grab s | theme=his leash | source=from the hook by the back door"
    - "bringing bring s | theme=it->his leash | beneficiary=to me"
  note: "world=other; style=typed; 'the dog needs to go out' is context (not the robot's motion)"
- id: hs-0019
  text: "hey um can you check if there's any milk left in the office fridge and if there is bring it over to my desk"
  tasks:
    - "check_state check c | theme=any milk | location=in the office fridge"
    - "check_state is c"
    - "bringing bring dp | theme=it->any milk | goal=to my desk"
  note: "world=office; style=asr; 'if there is' restates with no argument and merges"
- id: hs-0020
  text: "turn of teh tv in the livng room"
  tasks:
    - "switching turn s | state=of | theme=teh tv | location=in the livng room"
  note: "world=apartment; style=typed; typos: 'of' for 'off' (kept as the state word as written), teh, livng"
- id: hs-0021
  text: "First open the supply cupboard, then take out some paper and put it in the printer tray."
  tasks:
    - "opening open s | theme=the supply cupboard"
    - "taking take s | theme=some paper"
    - "placing put s | theme=it->some paper | goal=in the printer tray"
  note: "world=office; style=typed"
- id: hs-0022
  text: "Tom left his notebook on the kitchen table. Put it on his desk in the bedroom, would you?"
  tasks:
    - "placing Put s | theme=it | goal=on his desk in the bedroom"
  note: "world=apartment; style=typed; first sentence is context (what others did); 'it' names the notebook of the context, no co-reference"
- id: hs-0023
  text: "okay so first um close the back gate and then uh bring the watering can in from the garden and put it in the shed"
  tasks:
    - "closing close s | theme=the back gate"
    - "bringing bring s | theme=the watering can | source=from the garden"
    - "placing put s | theme=it->the watering can | goal=in the shed"
  note: "world=other; style=asr"
- id: hs-0024
  text: "come here"
  tasks:
    - "motion come s | goal=here"
  note: "world=apartment; style=typed"
- id: hs-0025
  text: "Could you look for a marker? Try the meeting room first, and if there isn't one on the whiteboard shelf, check the shared desk in the open space."
  tasks:
    - "searching look s | theme=a marker"
    - "searching Try s | location=the meeting room"
    - "check_state is c | theme=one->a marker | location=on the whiteboard shelf"
    - "searching check dn | location=the shared desk in the open space"
  note: "world=office; style=typed; a location test after searches carries the branch (as he-0149 / ha 'if they're not there'); the searches themselves are sequential"
- id: hs-0026
  text: "robot robot turn on the fan in the bedroom it's so hot in here"
  tasks:
    - "switching turn s | state=on | theme=the fan | location=in the bedroom"
  note: "world=apartment; style=asr; the heat is context"
- id: hs-0027
  text: "sam's keycard — is it in li's drawer? if yes bring it to reception"
  tasks:
    - "check_state is c | theme=it | location=in li's drawer"
    - "bringing bring dp | theme=it | goal=to reception"
  note: "world=office; style=typed; open case: left-dislocated topic 'sam's keycard' is no argument; the pronoun is the theme, unresolved (no earlier argument); question as condition with 'if yes'"
- id: hs-0028
  text: "Grab an apple and give it to Anna."
  tasks:
    - "taking Grab s | theme=an apple"
    - "bringing give s | theme=it->an apple | beneficiary=to Anna"
  note: "world=apartment; style=typed"
- id: hs-0029
  text: "is the dishwasher done? if it is, open it up so the dishes can dry"
  tasks:
    - "check_state is c | theme=the dishwasher | state=done"
    - "check_state is c | theme=it->the dishwasher"
    - "opening open dp | theme=it->the dishwasher"
  note: "world=other; style=typed; 'if it is' merges; 'so the dishes can dry' is a reason"
- id: hs-0030
  text: "um so li is gonna be late could you uh switch on the light in office a before maria gets in"
  tasks:
    - "switching switch s | state=on | theme=the light | location=in office a"
  note: "world=office; style=asr; the first clause is context; 'before maria gets in' only says when"
- id: hs-0031
  text: "power down the printer"
  tasks:
    - "switching power s | state=down | theme=the printer"
  note: "world=office; style=typed"
- id: hs-0032
  text: "hey robot can you can you bring me my phone i think it's on the sofa"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=my phone"
    - "check_state 's c | theme=it->my phone | location=on the sofa"
  note: "world=apartment; style=asr; 'i think it's ...' hedge after the request; 'can you can you' repetition"
- id: hs-0033
  text: "Before you do anything else, shut the front door, it's freezing."
  tasks:
    - "closing shut s | theme=the front door"
  note: "world=apartment; style=typed; 'Before you do anything else' only says when; the cold is context"
- id: hs-0034
  text: "Take the stapler from the user desk to Sam."
  tasks:
    - "bringing Take s | theme=the stapler | source=from the user desk | beneficiary=to Sam"
  note: "world=office; style=typed"
- id: hs-0035
  text: "uh turn the the heater in the basement off please"
  tasks:
    - "switching turn s | theme=the heater | location=in the basement | state=off"
  note: "world=other; style=asr"
- id: hs-0036
  text: "i think my glasses might be in the bedroom drawer. can u check and bring them if they're there"
  tasks:
    - "check_state be c | theme=my glasses | location=in the bedroom drawer"
    - "check_state check c"
    - "bringing bring dp | theme=them->my glasses"
    - "check_state 're c | theme=they->my glasses | location=there->in the bedroom drawer"
  note: "world=apartment; style=typed; open case: the bare 'can u check' tests the hedged fact, so it is a conditional check_state with no argument that merges into the hedge, as does 'if they're there'"
- id: hs-0037
  text: "so you know the report that came out of the printer just now could you haul it over to the meeting room and set it down on the table"
  tasks:
    - "bringing haul s | theme=it | goal=to the meeting room"
    - "placing set s | theme=it | goal=on the table"
  note: "world=office; style=asr; 'you know the report that came out of the printer' is context, so 'it' is unresolved"
- id: hs-0038
  text: "grab the mug off the kitchn counter and put it in the cupbaord"
  tasks:
    - "taking grab s | theme=the mug | source=off the kitchn counter"
    - "placing put s | theme=it->the mug | goal=in the cupbaord"
  note: "world=apartment; style=typed"
- id: hs-0039
  text: "Head over to the kitchenette and see whether the coffee machine is on."
  tasks:
    - "motion Head s | goal=to the kitchenette"
    - "check_state see s | theme=the coffee machine | state=on"
  note: "world=office; style=typed"
- id: hs-0040
  text: "Bring me the red mug from the bedroom, actually no, the normal mug from the kitchen is fine"
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the normal mug | source=from the kitchen"
  note: "world=apartment; style=typed; self-correction: the corrected theme and source count"
- id: hs-0041
  text: "Lily's game controller is somewhere in the living room, find it and put it on her bed."
  tasks:
    - "searching find s | theme=it"
    - "placing put s | theme=it | goal=on her bed"
  note: "world=other; style=typed; 'Lily's game controller is somewhere in the living room' is a plain statement (no hedge): context, so 'it' is unresolved"
- id: hs-0042
  text: "grandma wants the radio on in the kitchen can you um flip it on for her"
  tasks:
    - "switching flip s | theme=it | state=on | beneficiary=for her"
  note: "world=apartment; style=asr; 'grandma wants the radio on in the kitchen' is context (a wish stated before the request)"
- id: hs-0043
  text: "move forward two meters"
  tasks:
    - "motion move s | direction=forward"
  note: "world=office; style=typed; relative motion: direction=forward; the distance 'two meters' is left out, like the amount in ha-0211"
- id: hs-0044
  text: "hey um so when you're done with whatever you're doing could you take the folder from the filing cabinet and bring it to li in office b"
  tasks:
    - "taking take s | theme=the folder | source=from the filing cabinet"
    - "bringing bring s | theme=it->the folder | beneficiary=to li | goal=in office b"
  note: "world=office; style=asr; 'when you're done with whatever you're doing' only says when"
- id: hs-0045
  text: "Is the medicine in the bathroom cabinet? If not, look on the bathroom shelf, and if it's not there either, check the kitchen drawer."
  tasks:
    - "check_state Is c | theme=the medicine | location=in the bathroom cabinet"
    - "searching look dn | location=on the bathroom shelf"
    - "check_state 's c | theme=it->the medicine | location=there->on the bathroom shelf"
    - "searching check dn | location=the kitchen drawer"
  note: "world=apartment; style=typed; question as condition, bare 'if not'; 'if it's not there either' tests the second place (a new condition, no merge). The graph rules hang the look under the nearer same-sentence condition, so the gold graph does not nest the second test inside the first else branch"
- id: hs-0046
  text: "dryer on pls"
  tasks:
    - "switching on s | theme=dryer | state=on"
  note: "world=other; style=typed; open case: verbless command; the state word is the lexical unit and the state argument"
- id: hs-0047
  text: "tom i mean robot um pop into the bedroom and open the wardrobe"
  tasks:
    - "motion pop s | goal=into the bedroom"
    - "opening open s | theme=the wardrobe"
  note: "world=apartment; style=asr; self-correction of the addressee is no task"
- id: hs-0048
  text: "bring me my lunchbox from the office fridge unless sam already took it"
  tasks:
    - "bringing bring dn | beneficiary=me | theme=my lunchbox | source=from the office fridge"
    - "check_state took c | theme=it->my lunchbox"
  note: "world=office; style=typed; open case: 'unless sam already took it' is what another person did, but inside an unless-clause it is the condition the bring depends on (whether the lunchbox is gone); annotated as a conditional check_state on the predicate verb, the bring dependent_negative"
- id: hs-0049
  text: "robot spin around"
  tasks:
    - "motion spin s | direction=around"
  note: "world=apartment; style=asr; relative motion: direction=around (as ha-0221 'Turn around')"
- id: hs-0050
  text: "ok so um the blinds in the study can you close them and uh then turn on the desk lamp in there too"
  tasks:
    - "closing close s | theme=them"
    - "switching turn s | state=on | theme=the desk lamp | location=in there"
  note: "world=other; style=asr; open case: left-dislocated topic 'the blinds in the study' is no argument; the pronoun is the theme, unresolved"
- id: hs-0051
  text: "pls chek if theres a parcel at recepton and brng it to my desk"
  tasks:
    - "check_state chek c | theme=a parcel | location=at recepton"
    - "bringing brng dp | theme=it->a parcel | goal=to my desk"
  note: "world=office; style=typed; typos chek/theres/recepton/brng; 'check if X and bring it' read as 'bring it if there is one' (as he-0115 reads a question followed by a request)"
- id: hs-0052
  text: "The kettle's been on forever, switch it off and then put the milk back in the fridge."
  tasks:
    - "switching switch s | theme=it | state=off"
    - "placing put s | theme=the milk | goal=in the fridge"
  note: "world=apartment; style=typed; 'The kettle's been on forever' is a plain statement: context"
- id: hs-0053
  text: "Go to the meeting room. Turn on the projector. Then come back here."
  tasks:
    - "motion Go s | goal=to the meeting room"
    - "switching Turn s | state=on | theme=the projector"
    - "motion come s | goal=here"
  note: "world=office; style=typed"
- id: hs-0054
  text: "Anna's looking for the book she was reading. It should be on the bookshelf or the coffee table - go find it and give it to her."
  tasks:
    - "check_state be c | theme=It | location=on the bookshelf or the coffee table"
    - "motion go dp"
    - "searching find dp | theme=it"
    - "bringing give dp | theme=it | beneficiary=to her"
  note: "world=apartment; style=typed; first sentence is context; hedge ('should be') with the requests after it as its positive branch (as the ha hedge with two locations); the book is named only in the context, so the pronouns stay unresolved"
- id: hs-0055
  text: "I'm leaving for work, so unless it's already running, start the washing machine in the laundry room, and close the back door behind me."
  tasks:
    - "check_state 's c | theme=it | state=running"
    - "switching start dn | theme=the washing machine | location=in the laundry room"
    - "closing close dn | theme=the back door"
  note: "world=other; style=typed; unless; 'it' points forward to the washing machine (no earlier argument). Open case: by the README rule ', and' after a branch continues it, so the close is dependent_negative too; a person most likely means the back door to be closed in any case"
- id: hs-0056
  text: "uh li li needs her charger back can you drop it off on her desk it's it's on my desk right now"
  tasks:
    - "placing drop s | theme=it | goal=on her desk"
  note: "world=office; style=asr; 'li needs her charger back' is context; 'it's on my desk right now' is a plain statement (no hedge): context"
- id: hs-0057
  text: "turn left"
  tasks:
    - "motion turn s | direction=left"
  note: "world=apartment; style=typed; relative motion: direction=left (as he-0023)"
- id: hs-0058
  text: "Should you find a notebook in the meeting room, bring it to Maria. Otherwise don't worry about it."
  tasks:
    - "searching find c | theme=a notebook | location=in the meeting room"
    - "bringing bring dp | theme=it->a notebook | beneficiary=to Maria"
  note: "world=office; style=typed; 'Otherwise don't worry about it' carries no task"
- id: hs-0059
  text: "hey buddy uh could you maybe check if the light in the hallway is still on because i think i forgot it"
  tasks:
    - "check_state check s | theme=the light in the hallway | state=on"
  note: "world=apartment; style=asr; a check with nothing depending on it: sequential; 'i think i forgot it' is what the speaker did: context"
- id: hs-0060
  text: "snatch teh car keys off the kithcen island before jake grabs em"
  tasks:
    - "taking snatch s | theme=teh car keys | source=off the kithcen island"
  note: "world=other; style=typed; 'before jake grabs em' only says when"
- id: hs-0061
  text: "Could you please switch the TV on? The remote's probably on the sofa if you need it."
  tasks:
    - "switching switch s | theme=the TV | state=on"
    - "check_state 's c | theme=The remote | location=on the sofa"
  note: "world=apartment; style=typed; open case: the hedge ('probably') is about a tool, not the switched TV, so nothing depends on it: a conditional check_state with empty branches, the switch sequential; 'if you need it' carries no task"
- id: hs-0062
  text: "get sam a mug from the kitchenette"
  tasks:
    - "bringing get s | beneficiary=sam | theme=a mug | source=from the kitchenette"
  note: "world=office; style=typed"
- id: hs-0063
  text: "um robot i'm i'm in the bedroom and i need a towel could you grab one from the bathroom"
  tasks:
    - "bringing grab s | theme=one | source=from the bathroom"
  note: "world=apartment; style=asr; open case: 'grab one' has no beneficiary (taking by the surface rule) but the context ('i'm in the bedroom and i need a towel') says it is to be brought to the speaker: bringing (as he-0093 reads grab by meaning); 'i need a towel' before the request is context; 'one' names the towel of the context, unresolved"
- id: hs-0064
  text: "After you've dropped the parcel off at Maria's desk, swing by the print room and switch the printer on."
  tasks:
    - "placing dropped s | theme=the parcel | goal=at Maria's desk"
    - "motion swing s | goal=by the print room"
    - "switching switch s | theme=the printer | state=on"
  note: "world=office; style=typed; 'After you've dropped X' is a task done first (as hcv-0109 'Once you've closed the oven')"
- id: hs-0065
  text: "robot come here come here quick"
  tasks:
    - "motion come s | goal=here"
  note: "world=other; style=asr; the repeated 'come here' is one request (speech repetition), annotated once"
- id: hs-0066
  text: "if the front door is open close it"
  tasks:
    - "check_state is c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
  note: "world=apartment; style=typed; same wording as he-0059 in e_blind.yaml"
- id: hs-0067
  text: "Excuse me, I need the keycard of Li, it is in her drawer I think. Can you bring for me please?"
  tasks:
    - "check_state is c | theme=it | location=in her drawer"
    - "bringing bring dp | beneficiary=for me"
  note: "world=office; style=typed; 'I need the keycard of Li' before a request is context; 'it is in her drawer I think' is a hedge with the request as its positive branch; 'bring for me' has no theme word"
- id: hs-0068
  text: "Put the laptop on the desk."
  tasks:
    - "placing Put s | theme=the laptop | goal=on the desk"
  note: "world=apartment; style=typed"
- id: hs-0069
  text: "so like can you go to the print room and uh look in the supply cupboard for paper and if there's none then um just check the printer tray"
  tasks:
    - "motion go s | goal=to the print room"
    - "searching look s | location=in the supply cupboard | theme=paper"
    - "check_state 's c"
    - "searching check dn | location=the printer tray"
  note: "world=office; style=asr; 'if there's none' after a search is an existential copula condition (as he-0149), with no argument (as 'if there is none' in hb-0166); it cannot merge into the search (different type), so the search is sequential"
- id: hs-0070
  text: "switch on the dehumidifier in the basement, it smells damp down there"
  tasks:
    - "switching switch s | state=on | theme=the dehumidifier | location=in the basement"
  note: "world=other; style=typed; the smell is context"
- id: hs-0071
  text: "The milk's been out all morning. Stick it back in the fridge, and if the juice is out too put that away as well."
  tasks:
    - "placing Stick s | theme=it | goal=in the fridge"
    - "check_state is c | theme=the juice | state=out"
    - "placing put dp | theme=that->the juice"
  note: "world=apartment; style=typed; first sentence is context; 'put that away' has no goal phrase"
- id: hs-0072
  text: "Look for the stapler. If you can't find it anywhere, bring me the folder instead."
  tasks:
    - "searching Look c | theme=the stapler"
    - "searching find c | theme=it->the stapler"
    - "bringing bring dn | beneficiary=me | theme=the folder"
  note: "world=office; style=typed; restated failure merges; 'anywhere' left out of the arguments (as hcv-0111)"
- id: hs-0073
  text: "uh could you kill the lights in the hallway and and the lamp in the bedroom we're going to bed"
  tasks:
    - "switching kill s | theme=the lights in the hallway and and the lamp in the bedroom"
  note: "world=apartment; style=asr; open case: two devices in different places coordinated under one verb: the whole coordination is the theme (as ha-0253 'the tv and the lights in the living room'), since one location argument cannot hold both places; 'we're going to bed' is context"
- id: hs-0074
  text: "close the office fridge someone left it open again"
  tasks:
    - "closing close s | theme=the office fridge"
  note: "world=office; style=typed; 'someone left it open again' is context (as hd-0013)"
- id: hs-0075
  text: "can u gt me my notebok and pen from the desk"
  tasks:
    - "bringing gt s | beneficiary=me | theme=my notebok and pen | source=from the desk"
  note: "world=apartment; style=typed; typos gt/notebok"
- id: hs-0076
  text: "when the microwave beeps take the soup out and put it on the dining table"
  tasks:
    - "taking take s | theme=the soup"
    - "placing put s | theme=it->the soup | goal=on the dining table"
  note: "world=other; style=typed; open case: 'when the microwave beeps' is an event trigger (when + event verb), not a state test, so no task and no condition (as 'once it has boiled' in the ha files and 'when Tom comes home'); 'when/once + copula state' clauses are tested elsewhere in this file"
- id: hs-0077
  text: "hey robot whats uh is the coffee machine on in the kitchenette"
  tasks:
    - "check_state is s | theme=the coffee machine | state=on | location=in the kitchenette"
  note: "world=office; style=asr; pure question: one check_state, sequential; 'whats uh' is a false start"
- id: hs-0078
  text: "robot go to the kitchen"
  tasks:
    - "motion go s | goal=to the kitchen"
  note: "world=apartment; style=asr"
- id: hs-0079
  text: "Take the marker from the whiteboard shelf, give it to Li, and afterwards bring the notebook from the meeting table to... actually, just leave the notebook."
  tasks:
    - "taking Take s | theme=the marker | source=from the whiteboard shelf"
    - "bringing give s | theme=it->the marker | beneficiary=to Li"
  note: "world=office; style=typed; the bring of the notebook is withdrawn by the self-correction, and 'just leave the notebook' asks for no action"
- id: hs-0080
  text: "grandma's freezing, switch off the fan in the bedroom"
  tasks:
    - "switching switch s | state=off | theme=the fan | location=in the bedroom"
  note: "world=apartment; style=typed; 'grandma's freezing' is context"
- id: hs-0081
  text: "um so i think i left my uh my reading glasses in the car or maybe the garage can you go look"
  tasks:
    - "motion go s"
    - "searching look s"
  note: "world=other; style=asr; 'i think i left my reading glasses in the car or maybe the garage' is what the speaker did: context (as ha-0306), not a copula hedge; 'go look': go is a motion of its own"
- id: hs-0082
  text: "Fetch the keys from the shoe rack and put them on the kitchen table so I don't forget them."
  tasks:
    - "bringing Fetch s | theme=the keys | source=from the shoe rack"
    - "placing put s | theme=them->the keys | goal=on the kitchen table"
  note: "world=apartment; style=typed; fetch is bringing (docs/annotation.md, he-0050); the purpose clause is no task"
- id: hs-0083
  text: "uh turn the light in office a off nobody's in there"
  tasks:
    - "switching turn s | theme=the light | location=in office a | state=off"
  note: "world=office; style=asr; 'nobody's in there' is context"
- id: hs-0084
  text: "okay um so first bring the apple to tom and then uh after that bring the juice to anna and uh yeah that's it"
  tasks:
    - "bringing bring s | theme=the apple | beneficiary=to tom"
    - "bringing bring s | theme=the juice | beneficiary=to anna"
  note: "world=apartment; style=asr"
- id: hs-0085
  text: "waht's in li's drawer? open it and check if the chager is in there"
  tasks:
    - "opening open s | theme=it"
    - "check_state check s | theme=the chager | location=in there"
  note: "world=office; style=typed; open case: the wh-question 'waht's in li's drawer?' is answered by the requests that follow: no task; 'it' names the drawer of the question, unresolved; typos waht/chager"
- id: hs-0086
  text: "Whenever you get a chance, could you crack open the bedroom drawer and see if my glasses are in there?"
  tasks:
    - "opening open s | theme=the bedroom drawer"
    - "check_state see s | theme=my glasses | location=in there"
  note: "world=apartment; style=typed; 'crack open': open is the lexical unit (as hb-0099); 'Whenever you get a chance' only says when"
- id: hs-0087
  text: "haul the recycling bin out to the curb and then bring the empty trash can back in"
  tasks:
    - "bringing haul s | theme=the recycling bin | goal=to the curb"
    - "bringing bring s | theme=the empty trash can"
  note: "world=other; style=typed"
- id: hs-0088
  text: "robot um back up back up a little you're blocking the door"
  tasks:
    - "motion back s | direction=up"
  note: "world=office; style=asr; relative motion, repeated 'back up': one task, direction=up (the particle next to the first 'back', as in hs-0017); the amount 'a little' is left out (ha-0211)"
- id: hs-0089
  text: "I'm expecting a call, bring me my phone from the living room and if it's not there try the bedroom"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my phone | source=from the living room"
    - "check_state 's c | theme=it->my phone | location=there->from the living room"
    - "searching try dn | location=the bedroom"
  note: "world=apartment; style=typed; failure clause that restates where the object should be (as the ha fetch-spectacles example): the bring is sequential, the location test carries the else branch"
- id: hs-0090
  text: "Sam wants coffee. Turn on the coffee machine and bring a mug to his desk in the open space."
  tasks:
    - "switching Turn s | state=on | theme=the coffee machine"
    - "bringing bring s | theme=a mug | goal=to his desk in the open space"
  note: "world=office; style=typed; 'Sam wants coffee' is context"
- id: hs-0091
  text: "is the tv on?"
  tasks:
    - "check_state is s | theme=the tv | state=on"
  note: "world=apartment; style=typed; pure question: one check_state, sequential"
- id: hs-0092
  text: "could you fetch the report from the printer tray for me please"
  tasks:
    - "bringing fetch s | theme=the report | source=from the printer tray | beneficiary=for me"
  note: "world=office; style=typed"
- id: hs-0093
  text: "hey um can you let the uh open the back door for the dog he's scratching at it"
  tasks:
    - "opening open s | theme=the back door | beneficiary=for the dog"
  note: "world=other; style=asr; 'let the uh' is an abandoned start; the scratching is context"
- id: hs-0094
  text: "Grab the red mug from the bedroom and bring it to the kitchen, then put it in the cupboard."
  tasks:
    - "taking Grab s | theme=the red mug | source=from the bedroom"
    - "bringing bring s | theme=it->the red mug | goal=to the kitchen"
    - "placing put s | theme=it->the red mug | goal=in the cupboard"
  note: "world=apartment; style=typed"
- id: hs-0095
  text: "so um maria asked me to ask you uh can you bring the the projector no the marker from the meeting room to her desk"
  tasks:
    - "bringing bring s | theme=the marker | source=from the meeting room | goal=to her desk"
  note: "world=office; style=asr; self-correction: the corrected theme counts; 'maria asked me to ask you' is context"
- id: hs-0096
  text: "hey robot, Tom's laptop is on the sofa, put it back on his desk pls"
  tasks:
    - "placing put s | theme=it | goal=on his desk"
  note: "world=apartment; style=typed; a plain statement ('Tom's laptop is on the sofa') is context"
- id: hs-0097
  text: "Unless the printer is already on, turn it on and put paper in the tray."
  tasks:
    - "check_state is c | theme=the printer | state=on"
    - "switching turn dn | theme=it->the printer | state=on@2"
    - "placing put dn | theme=paper | goal=in the tray"
  note: "world=office; style=typed; sentence-initial unless governing both tasks joined by 'and' (as he-0087)"
- id: hs-0098
  text: "um where's the remote can you find the remote"
  tasks:
    - "searching find s | theme=the remote"
  note: "world=apartment; style=asr; 'where's the remote' is a wh-question answered by the request: no task"
- id: hs-0099
  text: "My tablet's dying. I think the charger is in Jake's room or maybe in the study. Find it and bring it to me in the kitchen."
  tasks:
    - "check_state is c | theme=the charger | location=in Jake's room or maybe in the study"
    - "searching Find dp | theme=it->the charger"
    - "bringing bring dp | theme=it->the charger | beneficiary=to me | goal=in the kitchen"
  note: "world=other; style=typed; 'My tablet's dying' is context; 'I think' hedge with two places, the requests after it as its positive branch (as the ha hedge with two locations)"
- id: hs-0100
  text: "go to reception"
  tasks:
    - "motion go s | goal=to reception"
  note: "world=office; style=typed"
- id: hs-0101
  text: "Pls shut the cuboard door and the fridge, somone left both open"
  tasks:
    - "closing shut s | theme=the cuboard door and the fridge"
  note: "world=apartment; style=typed; coordinated themes under one verb (as hc-0110); the second clause is context"
- id: hs-0102
  text: "I'm not sure where I left my laptop. It could be on the shared desk or in the meeting room. Find it and bring it back to my desk, and if it's in neither place, check the kitchenette too."
  tasks:
    - "check_state be c | theme=It | location=on the shared desk or in the meeting room"
    - "searching Find dp | theme=it"
    - "bringing bring dp | theme=it | goal=to my desk"
    - "check_state 's c | theme=it"
    - "searching check dn | location=the kitchenette"
  note: "world=office; style=typed; first sentence is context; hedge ('could be') with the requests as its positive branch; open case: 'if it's in neither place' restates the hedge negatively, so it is a conditional check_state without the negated location ('neither place' is the negation) that merges into the hedge, and the check is its else branch"
- id: hs-0103
  text: "robot uh turn around and come back to the kitchen"
  tasks:
    - "motion turn s | direction=around"
    - "motion come s | goal=to the kitchen"
  note: "world=apartment; style=asr; 'turn around' is relative motion: direction=around (ha-0221); 'come back to the kitchen' has only the goal, 'back' unmarked (as ha-0052 'come back to the living room')"
- id: hs-0104
  text: "Turn off the AC in the bedroom, open the blinds, and then bring the cat food from the pantry to the laundry room."
  tasks:
    - "switching Turn s | state=off | theme=the AC | location=in the bedroom"
    - "opening open s | theme=the blinds"
    - "bringing bring s | theme=the cat food | source=from the pantry | goal=to the laundry room"
  note: "world=other; style=typed"
- id: hs-0105
  text: "If the radio's on, turn it down... I mean, off."
  tasks:
    - "check_state 's c | theme=the radio | state=on"
    - "switching turn dp | theme=it->the radio | state=off"
  note: "world=apartment; style=typed; self-correction of the state: 'down' is replaced by the corrected 'off'"
- id: hs-0106
  text: "uh hey so um put the lunchbox back in the fridge the office fridge yeah"
  tasks:
    - "placing put s | theme=the lunchbox | goal=the office fridge"
  note: "world=office; style=asr; open case: self-correction of the goal 'in the fridge' by 'the office fridge', which has no preposition; the corrected phrase is the goal as written"
- id: hs-0107
  text: "It's 8, grandma needs her medicine. Bring it to her with a glass of water, well, the water bottle is fine."
  tasks:
    - "bringing Bring s | theme=it | beneficiary=to her"
  note: "world=apartment; style=typed; 'It's 8, grandma needs her medicine' is context before a request; open case: 'with a glass of water, well, the water bottle is fine' adds a second object without a verb (elided, as hc-0035): not a task and not in the theme"
- id: hs-0108
  text: "Drop off the folder in office b on li's desk."
  tasks:
    - "placing Drop s | theme=the folder | goal=in office b on li's desk"
  note: "world=office; style=typed; open case: 'in office b on li's desk' read as one goal (the folder is kept in the open space, so 'in office b' is where it goes, not which folder)"
- id: hs-0109
  text: "hey come back"
  tasks:
    - "motion come s"
  note: "world=apartment; style=asr"
- id: hs-0110
  text: "so uh lily left her bike helmet in the hallway again can you take it out to the garage and hang it up"
  tasks:
    - "bringing take s | theme=it | goal=to the garage"
  note: "world=other; style=asr; 'lily left her bike helmet in the hallway again' is context; 'take it out to PLACE' is bringing; hanging up is not a task type (as hc-0111)"
- id: hs-0111
  text: "Is the keycard on Li's desk? If it isn't, open her drawer and look there. Either way, close the drawer afterwards."
  tasks:
    - "check_state Is c | theme=the keycard | location=on Li's desk"
    - "check_state is c | theme=it->the keycard"
    - "opening open dn | theme=her drawer"
    - "searching look dn | location=there->her drawer"
    - "closing close s | theme=the drawer"
  note: "world=office; style=typed; question as condition, restated 'if it isn't' merges; 'Either way' in a new sentence ends the branch"
- id: hs-0112
  text: "i dropped my pen somewhere in the bedroom, could you look for it? probably under the desk"
  tasks:
    - "searching look s | theme=it"
  note: "world=apartment; style=typed; 'i dropped my pen somewhere in the bedroom' is what the speaker did: context; open case: 'probably under the desk' is a hedge with no verb at all, so there is no token for a check_state: no task"
- id: hs-0113
  text: "robot head over to the print room please"
  tasks:
    - "motion head s | goal=to the print room"
  note: "world=office; style=asr"
- id: hs-0114
  text: "Tom will be home in 10 minutes. Switch on the hallway light and the lamp in the bedroom before he arrives."
  tasks:
    - "switching Switch s | state=on | theme=the hallway light and the lamp in the bedroom"
  note: "world=apartment; style=typed; first sentence is context; 'before he arrives' only says when; coordinated devices in different places: the whole coordination is the theme (as hs-0073)"
- id: hs-0115
  text: "tak the stapler to the meting room and leave it on the tabel"
  tasks:
    - "bringing tak s | theme=the stapler | goal=to the meting room"
    - "placing leave s | theme=it->the stapler | goal=on the tabel"
  note: "world=office; style=typed; typos tak/meting/tabel; take to a place is bringing"
- id: hs-0116
  text: "ceiling fan off in the dining room"
  tasks:
    - "switching off s | theme=ceiling fan | state=off | location=in the dining room"
  note: "world=other; style=typed; open case: verbless command; the state word is the lexical unit and the state argument"
- id: hs-0117
  text: "can you um check whether the the milk is in the fridge and if it is bring it here and and a mug too"
  tasks:
    - "check_state check c | theme=the milk | location=in the fridge"
    - "check_state is@2 c | theme=it->the milk"
    - "bringing bring dp | theme=it->the milk | goal=here"
  note: "world=apartment; style=asr; restated 'if it is' merges; 'and and a mug too' adds an elided second object: no task (as hc-0035)"
- id: hs-0118
  text: "Once you're done at reception, come to the kitchenette and open the fridge for me, my hands are full."
  tasks:
    - "motion come s | goal=to the kitchenette"
    - "opening open s | theme=the fridge | beneficiary=for me"
  note: "world=office; style=typed; 'Once you're done at reception' only says when (about the robot); 'my hands are full' is context"
- id: hs-0119
  text: "Take the book from the bookshelf and give it to Anna, she's in the bedroom."
  tasks:
    - "taking Take s | theme=the book | source=from the bookshelf"
    - "bringing give s | theme=it->the book | beneficiary=to Anna"
  note: "world=apartment; style=typed; 'she's in the bedroom' is context"
- id: hs-0120
  text: "okay so the meeting starts at ten so um before then can you like switch on the projector and put a marker and the notebook on the meeting table"
  tasks:
    - "switching switch s | state=on | theme=the projector"
    - "placing put s | theme=a marker and the notebook | goal=on the meeting table"
  note: "world=office; style=asr; the meeting time and 'before then' only say when"
- id: hs-0121
  text: "open the kitchen drawer pls"
  tasks:
    - "opening open s | theme=the kitchen drawer"
  note: "world=apartment; style=typed"
- id: hs-0122
  text: "Could you kindly bring the parcel waiting at the reception desk up to Maria in office A? Thank you so much, you're a lifesaver."
  tasks:
    - "bringing bring s | theme=the parcel waiting at the reception desk | beneficiary=to Maria | goal=in office A"
  note: "world=office; style=typed; the reduced relative stays in the theme (as 'the one on the counter' in the ha files); the thanks carry no task"
- id: hs-0123
  text: "um hey could you put the uh the umbrella by the front door it's supposed to rain"
  tasks:
    - "placing put s | theme=the umbrella | goal=by the front door"
  note: "world=other; style=asr; 'it's supposed to rain' is the reason (weather, nothing depends on it): context"
- id: hs-0124
  text: "If there's any juice left, bring it to me. If not, water's fine."
  tasks:
    - "check_state 's c | theme=any juice"
    - "bringing bring dp | theme=it->any juice | beneficiary=to me"
  note: "world=apartment; style=typed; open case: 'If not, water's fine' asks for water in the else branch but has no task-evoking word (the only verb is the copula of 'water's'), so the else branch is empty"
- id: hs-0125
  text: "so so the printer's making a weird noise can you just power it down"
  tasks:
    - "switching power s | theme=it | state=down"
  note: "world=office; style=asr; the noise is context"
- id: hs-0126
  text: "Switch the kettle on, then bring the coffee and a mug to the kitchen table."
  tasks:
    - "switching Switch s | theme=the kettle | state=on"
    - "bringing bring s | theme=the coffee and a mug | goal=to the kitchen table"
  note: "world=apartment; style=typed"
- id: hs-0127
  text: "li needs paper. get some from the supply cupboard and put it on her desk"
  tasks:
    - "taking get s | theme=some | source=from the supply cupboard"
    - "placing put s | theme=it | goal=on her desk"
  note: "world=office; style=typed; 'li needs paper' is context; 'some' and 'it' name the paper of the context, unresolved"
- id: hs-0128
  text: "whre are my glasess?? look in the bedrom pls"
  tasks:
    - "searching look s | location=in the bedrom"
  note: "world=apartment; style=typed; 'whre are my glasess??' is a wh-question answered by the request: no task"
- id: hs-0129
  text: "Open the garage door, I'm pulling in."
  tasks:
    - "opening Open s | theme=the garage door"
  note: "world=other; style=typed"
- id: hs-0130
  text: "hey robot um is the the fan in the bedroom on i can hear something"
  tasks:
    - "check_state is s | theme=the fan in the bedroom | state=on"
  note: "world=apartment; style=asr; pure question: one check_state, sequential; the noise is context"
- id: hs-0131
  text: "Put the charger in Li's drawer and close it."
  tasks:
    - "placing Put s | theme=the charger | goal=in Li's drawer"
    - "closing close s | theme=it"
  note: "world=office; style=typed; 'it' is the drawer named inside the goal: no co-reference marked (as the ha 'it refers to the drawer inside a location')"
- id: hs-0132
  text: "Go forward a little, then turn right and stop at the sofa."
  tasks:
    - "motion Go s | direction=forward"
    - "motion turn s | direction=right"
    - "motion stop s | goal=at the sofa"
  note: "world=apartment; style=typed; relative motion: 'Go forward a little' direction=forward (amount 'a little' left out, ha-0211), 'turn right' direction=right; 'stop at X' is motion with a goal"
- id: hs-0133
  text: "uh could you go see if sam is at his desk no wait just just take this mug to the kitchenette"
  tasks:
    - "bringing take s | theme=this mug | goal=to the kitchenette"
  note: "world=office; style=asr; self-correction: 'go see if sam is at his desk' is withdrawn ('no wait')"
- id: hs-0134
  text: "My son spilled cereal everywhere in the kitchen. Bring the vacuum from the hall closet, and if you can't find it, grab the broom from the garage."
  tasks:
    - "bringing Bring s | theme=the vacuum | source=from the hall closet"
    - "searching find c | theme=it->the vacuum"
    - "bringing grab dn | theme=the broom | source=from the garage"
  note: "world=other; style=typed; first sentence is context; restated failure after a bringing task (as the ha towel example: bring sequential, find conditional); 'grab' substitutes for the bring: bringing (as he-0093)"
- id: hs-0135
  text: "put the leftover pizza in the fridge"
  tasks:
    - "placing put s | theme=the leftover pizza | goal=in the fridge"
  note: "world=other; style=typed"
- id: hs-0136
  text: "Should the office fridge be open, close it. Should the coffee machine still be on, turn it off. I'm leaving for the day."
  tasks:
    - "check_state be c | theme=the office fridge | state=open"
    - "closing close dp | theme=it->the office fridge"
    - "check_state be c | theme=the coffee machine | state=on"
    - "switching turn dp | theme=it->the coffee machine | state=off"
  note: "world=office; style=typed; two inverted 'should' conditionals; the last sentence is context"
- id: hs-0137
  text: "grandma here um dear could you bring me the remote i want to watch my show and and turn the tv on too"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the remote"
    - "switching turn s | theme=the tv | state=on"
  note: "world=apartment; style=asr; 'i want to watch my show' is context"
- id: hs-0138
  text: "grab the folder off the shared desk"
  tasks:
    - "taking grab s | theme=the folder | source=off the shared desk"
  note: "world=office; style=typed"
- id: hs-0139
  text: "Anna said she left her keys on the kitchen counter, but I bet they're on the shoe rack. Check both and bring them to her."
  tasks:
    - "check_state 're c | theme=they | location=on the shoe rack"
    - "searching Check dp | location=both"
    - "bringing bring dp | theme=them | beneficiary=to her"
  note: "world=apartment; style=typed; 'Anna said she left ...' is reported context; 'I bet they're on the shoe rack' is a hedge; the requests after it read as its positive branch per the hedge convention, though a person means 'check both places' in any case; the keys are named only in the context, so the pronouns are unresolved"
- id: hs-0140
  text: "robot um go upstairs and uh turn off the light in the kids room they're supposed to be asleep"
  tasks:
    - "motion go s | goal=upstairs"
    - "switching turn s | state=off | theme=the light | location=in the kids room"
  note: "world=other; style=asr; 'upstairs' as goal (as he-0045); 'they're supposed to be asleep' is a hedge about people with nothing depending on it: context (as hb b_complex_5)"
- id: hs-0141
  text: "Bring a notebook from the meeting room to the open space. If there's no notebook in there, a folder from the filing cabinet will do."
  tasks:
    - "bringing Bring s | theme=a notebook | source=from the meeting room | goal=to the open space"
    - "check_state 's c | theme=notebook | location=in there->from the meeting room"
  note: "world=office; style=typed; 'no notebook' is negation: the test is 'there's a notebook in there'; open case: 'a folder from the filing cabinet will do' asks for a folder in that case but has no task-evoking word, so the branch is empty"
- id: hs-0142
  text: "um tv off please"
  tasks:
    - "switching off s | theme=tv | state=off"
  note: "world=apartment; style=asr; open case: verbless command; the state word is the lexical unit and the state argument"
- id: hs-0143
  text: "hey buddy um could you pop over to the kitchenette and open the office fridge and see if my lunchbox is in there"
  tasks:
    - "motion pop s | goal=to the kitchenette"
    - "opening open s | theme=the office fridge"
    - "check_state see s | theme=my lunchbox | location=in there"
  note: "world=office; style=asr; a check with nothing depending on it: sequential"
- id: hs-0144
  text: "turn on teh lamp on the desk, i cant see anyting"
  tasks:
    - "switching turn s | state=on | theme=teh lamp | location=on the desk"
  note: "world=apartment; style=typed; device placed by a phrase: theme plus location; the second clause is context"
- id: hs-0145
  text: "Take the report to the meeting room, then come back and bring me the stapler."
  tasks:
    - "bringing Take s | theme=the report | goal=to the meeting room"
    - "motion come s"
    - "bringing bring s | beneficiary=me | theme=the stapler"
  note: "world=office; style=typed"
- id: hs-0146
  text: "set the laundry basket down in the laundry room next to the dryer"
  tasks:
    - "placing set s | theme=the laundry basket | goal=in the laundry room next to the dryer"
  note: "world=other; style=typed"
- id: hs-0147
  text: "uh so i'm on the sofa and i can't get up my back hurts can you get me the book from the the bookshelf"
  tasks:
    - "bringing get@2 s | beneficiary=me | theme=the book | source=from the the bookshelf"
  note: "world=apartment; style=asr; the first clauses are context; the repeated 'the' stays inside the source span"
- id: hs-0148
  text: "Is the office light in office A on?"
  tasks:
    - "check_state Is s | theme=the office light in office A | state=on"
  note: "world=office; style=typed; pure question: one check_state, sequential; the place phrase stays in the theme (as hcv-0098)"
- id: hs-0149
  text: "When Tom gets back, give him the keys. Until then, leave them on the shoe rack."
  tasks:
    - "bringing give s | beneficiary=him | theme=the keys"
    - "placing leave s | theme=them->the keys | goal=on the shoe rack"
  note: "world=apartment; style=typed; 'When Tom gets back' is a temporal trigger on a person: no test (as 'as soon as Tom comes home'); open case: 'Until then' means the placing happens first, which textual order and sequential labels cannot express"
- id: hs-0150
  text: "um so the coffee machine needs to warm up can you switch it on now and then in like ten minutes bring me a mug"
  tasks:
    - "switching switch s | theme=it | state=on"
    - "bringing bring s | beneficiary=me | theme=a mug"
  note: "world=office; style=asr; the warm-up is context; 'in like ten minutes' only says when"
- id: hs-0151
  text: "could you get the laptop from the bedroom"
  tasks:
    - "taking get s | theme=the laptop | source=from the bedroom"
  note: "world=apartment; style=typed; 'get X from Y' with nobody served is taking (hb note, hcv-0012)"
- id: hs-0152
  text: "Pick up the marker from the meeting table and put it back on the whiteboard shelf."
  tasks:
    - "taking Pick s | theme=the marker | source=from the meeting table"
    - "placing put s | theme=it->the marker | goal=on the whiteboard shelf"
  note: "world=office; style=typed"
- id: hs-0153
  text: "hey can you can you bring my slippers from the bedroom my feet are cold"
  tasks:
    - "bringing bring s | theme=my slippers | source=from the bedroom"
  note: "world=other; style=asr; 'my feet are cold' is context"
- id: hs-0154
  text: "First close the front door. After that, switch off the hallway light. Then come to the living room."
  tasks:
    - "closing close s | theme=the front door"
    - "switching switch s | state=off | theme=the hallway light"
    - "motion come s | goal=to the living room"
  note: "world=apartment; style=typed"
- id: hs-0155
  text: "uh yeah robot is there a parcel at reception"
  tasks:
    - "check_state is s | theme=a parcel | location=at reception"
  note: "world=office; style=asr; pure existential question: one check_state, sequential"
- id: hs-0156
  text: "Robot, please, the milk, you put in fridge now, yes? And close."
  tasks:
    - "placing put s | theme=the milk | goal=in fridge"
    - "closing close s"
  note: "world=apartment; style=typed; open case: broken wording; the fronted topic 'the milk' is the theme of put (no pronoun stands for it); 'And close.' closes the fridge, which is not repeated: no theme"
- id: hs-0157
  text: "take my mug to the kitchenette and leave it on the counter, thx"
  tasks:
    - "bringing take s | theme=my mug | goal=to the kitchenette"
    - "placing leave s | theme=it->my mug | goal=on the counter"
  note: "world=office; style=typed"
- id: hs-0158
  text: "Look for Grandma's glasses in the living room. If they aren't there, try the bathroom shelf. Failing that, just bring her the book and she'll manage without."
  tasks:
    - "searching Look s | theme=Grandma's glasses | location=in the living room"
    - "check_state are c | theme=they->Grandma's glasses | location=there->in the living room"
    - "searching try dn | location=the bathroom shelf"
    - "bringing bring dn | beneficiary=her | theme=the book"
  note: "world=apartment; style=typed; location test after a search carries the branch (as he-0149); open case: 'Failing that' hangs on the failure of the try, which is itself a dependent, so it cannot be a condition; the bring is labelled dependent_negative and the graph puts it in the same else branch; 'she'll manage without' is context"
- id: hs-0159
  text: "can u turn off the micorwave its been beeping for ages"
  tasks:
    - "switching turn s | state=off | theme=the micorwave"
  note: "world=other; style=typed; typo micorwave; 'its been beeping' is context"
- id: hs-0160
  text: "robot move back two steps"
  tasks:
    - "motion move s | direction=back"
  note: "world=apartment; style=asr; relative motion: direction=back; the distance 'two steps' is left out, like the amount in ha-0211"
- id: hs-0161
  text: "Go see if Li's at her desk. If she is, give her the charger. If she's not, leave it in her drawer."
  tasks:
    - "motion Go s"
    - "check_state see c | theme=Li | location=at her desk"
    - "check_state is c | theme=she->Li"
    - "bringing give dp | beneficiary=her->Li | theme=the charger"
    - "check_state 's c | theme=she->Li"
    - "placing leave dn | theme=it->the charger | goal=in her drawer"
  note: "world=office; style=typed; 'go see': go is a motion of its own; both restatements merge into the see test"
- id: hs-0162
  text: "bring tom his phone, he's in the bedroom"
  tasks:
    - "bringing bring s | beneficiary=tom | theme=his phone"
  note: "world=apartment; style=typed; 'he's in the bedroom' is context"
- id: hs-0163
  text: "um so it's sam's birthday today and uh we hid a parcel at reception can you bring it to the meeting room and set it on the table quick before he sees"
  tasks:
    - "bringing bring s | theme=it | goal=to the meeting room"
    - "placing set s | theme=it | goal=on the table"
  note: "world=office; style=asr; the birthday and 'we hid a parcel at reception' are context, so 'it' is unresolved; 'before he sees' only says when"
- id: hs-0164
  text: "turn off everything in the bedroom, the lamp and the fan"
  tasks:
    - "switching turn s | state=off | theme=the lamp and the fan | location=in the bedroom"
  note: "world=apartment; style=typed; open case: 'everything in the bedroom, the lamp and the fan': the appositive names the devices, so it is the theme and 'in the bedroom' the location; 'everything' is left out"
- id: hs-0165
  text: "Go down to the basement and check if the freezer door is shut. Close it if it isn't."
  tasks:
    - "motion Go s | goal=to the basement"
    - "check_state check c | theme=the freezer door | state=shut"
    - "closing Close dn | theme=it->the freezer door"
    - "check_state is c | theme=it->the freezer door"
  note: "world=other; style=typed; condition after its dependent in the next sentence; 'if it isn't' restates and merges"
- id: hs-0166
  text: "put the fruit bowl on the dining table robot"
  tasks:
    - "placing put s | theme=the fruit bowl | goal=on the dining table"
  note: "world=other; style=asr"
- id: hs-0167
  text: "Bring me the paper from the print room. A whole pack, not just a few sheets."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the paper | source=from the print room"
  note: "world=office; style=typed; the second sentence only specifies the amount: no task"
- id: hs-0168
  text: "so um could you uh bring the kettle over to the table no wait just switch it on where it is"
  tasks:
    - "switching switch s | theme=it | state=on"
  note: "world=apartment; style=asr; self-correction: the bring is withdrawn ('no wait'); 'it' names the kettle of the withdrawn request, unresolved; 'where it is' is no argument"
- id: hs-0169
  text: "Hey, swing by Maria's desk and see if my folder's there. If it is, bring it back; if not, don't bother."
  tasks:
    - "motion swing s | goal=by Maria's desk"
    - "check_state see c | theme=my folder | location=there->by Maria's desk"
    - "check_state is c | theme=it->my folder"
    - "bringing bring dp | theme=it->my folder"
  note: "world=office; style=typed; 'if it is' merges; 'if not, don't bother' carries no task"
- id: hs-0170
  text: "um robot could you uh go turn the porch light off it's it's morning already"
  tasks:
    - "motion go s"
    - "switching turn s | theme=the porch light | state=off"
  note: "world=other; style=asr; 'go turn': go is a motion of its own; the morning is context"
- id: hs-0171
  text: "i think i left the medicine on the kitchen table earlier, can you put it back in the bathroom cabinet"
  tasks:
    - "placing put s | theme=it | goal=in the bathroom cabinet"
  note: "world=apartment; style=typed; 'i think i left the medicine on the kitchen table' is what the speaker did: context (as ha-0306)"
- id: hs-0172
  text: "pleaes switch of the projecter"
  tasks:
    - "switching switch s | state=of | theme=the projecter"
  note: "world=office; style=typed; typos: 'of' for 'off' (kept as the state word as written), pleaes, projecter"
- id: hs-0173
  text: "Come to the bedroom and open the drawer."
  tasks:
    - "motion Come s | goal=to the bedroom"
    - "opening open s | theme=the drawer"
  note: "world=apartment; style=typed"
- id: hs-0174
  text: "hey robot could you go check the print room and see if the printer's on and if it's off like turn it on i've got something to print"
  tasks:
    - "motion go s"
    - "searching check s | location=the print room"
    - "check_state see s | theme=the printer | state=on"
    - "check_state 's@2 c | theme=it->the printer | state=off"
    - "switching turn dp | theme=it->the printer | state=on"
  note: "world=office; style=asr; 'go check': go is a motion; checking a place is searching (as the ha medicine-cabinet example); the restated test has the opposite state, so it is a new condition and carries the branch (as hcv-0126)"
- id: hs-0175
  text: "Turn the radio off in the kitchen, Anna's trying to sleep."
  tasks:
    - "switching Turn s | theme=the radio | state=off | location=in the kitchen"
  note: "world=apartment; style=typed; the reason is context"
- id: hs-0176
  text: "Go to the kitchenette, take the milk from the fridge, and bring it to the meeting room along with a mug."
  tasks:
    - "motion Go s | goal=to the kitchenette"
    - "taking take s | theme=the milk | source=from the fridge"
    - "bringing bring s | theme=it->the milk | goal=to the meeting room"
  note: "world=office; style=typed; 'along with a mug' adds a second object after the goal: not in the theme (as hc-0035)"
- id: hs-0177
  text: "robot can you turn on the radio no actually the tv turn on the tv"
  tasks:
    - "switching turn@2 s | state=on | theme=the tv@2"
  note: "world=apartment; style=asr; self-correction: only the corrected request counts"
- id: hs-0178
  text: "Is the back gate shut? Jake's always leaving it open and the dog gets out."
  tasks:
    - "check_state Is s | theme=the back gate | state=shut"
  note: "world=other; style=typed; open case: a pure question followed by context; no request to close it is made, so the check is sequential"
- id: hs-0179
  text: "haul the laptop and the notebook over to the kitchen table, i'm working in there today"
  tasks:
    - "bringing haul s | theme=the laptop and the notebook | goal=to the kitchen table"
  note: "world=apartment; style=typed; the reason is context"
- id: hs-0180
  text: "okay um so after you drop the report at maria's desk uh could you grab me the the stapler from the shared desk"
  tasks:
    - "placing drop s | theme=the report | goal=at maria's desk"
    - "bringing grab s | beneficiary=me | theme=the stapler | source=from the shared desk"
  note: "world=office; style=asr; 'after you drop X' is a task done first; 'grab me X' is bringing"
- id: hs-0181
  text: "open the filing cabinet"
  tasks:
    - "opening open s | theme=the filing cabinet"
  note: "world=office; style=typed"
- id: hs-0182
  text: "Would you mind terribly fetching me a pen from the bedroom? I'm doing the crossword and mine has just run dry. And while you're up, the radio might be nice too, switched on I mean."
  tasks:
    - "bringing fetching s | beneficiary=me | theme=a pen | source=from the bedroom"
    - "switching switched s | theme=the radio | state=on"
  note: "world=apartment; style=typed; the crossword sentence is context; open case: 'the radio might be nice too, switched on I mean' is a polite request, not a hedge about the world: one switching task on the participle 'switched'"
- id: hs-0183
  text: "um can you grab the the toaster no i mean the bread from the pantry and put it by the toaster"
  tasks:
    - "taking grab s | theme=the bread | source=from the pantry"
    - "placing put s | theme=it->the bread | goal=by the toaster"
  note: "world=other; style=asr; self-correction of the theme"
- id: hs-0184
  text: "leave the keycard at reception for sam"
  tasks:
    - "placing leave s | theme=the keycard | goal=at reception | beneficiary=for sam"
  note: "world=office; style=typed"
- id: hs-0185
  text: "hey robot uh what's the uh is the kettle still on"
  tasks:
    - "check_state is s | theme=the kettle | state=on"
  note: "world=apartment; style=asr; pure question; 'what's the uh' is a false start"
- id: hs-0186
  text: "Li asked me to ask you: bring her charger from her desk to the meeting room, she's presenting."
  tasks:
    - "bringing bring s | theme=her charger | source=from her desk | goal=to the meeting room"
  note: "world=office; style=typed; 'Li asked me to ask you' and 'she's presenting' are context"
- id: hs-0187
  text: "robot go to the hallway and wait there"
  tasks:
    - "motion go s | goal=to the hallway"
  note: "world=apartment; style=asr; waiting is not a task type"
- id: hs-0188
  text: "If Maria is in her office, turn her light on. Otherwise leave it off."
  tasks:
    - "check_state is c | theme=Maria | location=in her office"
    - "switching turn dp | theme=her light | state=on"
  note: "world=office; style=typed; 'Otherwise leave it off' asks for no action: the else branch is empty"
- id: hs-0189
  text: "cna you put teh remote back on the coffe table"
  tasks:
    - "placing put s | theme=teh remote | goal=on the coffe table"
  note: "world=apartment; style=typed; typos cna/teh/coffe"
- id: hs-0190
  text: "Take the wet towels out of the washer and put them in the dryer, then start the dryer."
  tasks:
    - "taking Take s | theme=the wet towels | source=out of the washer"
    - "placing put s | theme=them->the wet towels | goal=in the dryer"
    - "switching start s | theme=the dryer"
  note: "world=other; style=typed"
- id: hs-0191
  text: "uh anna um anna's friend is here can you open the front door"
  tasks:
    - "opening open s | theme=the front door"
  note: "world=apartment; style=asr; the visitor is context"
- id: hs-0192
  text: "Take the notebook off the meeting table and put it on my desk. Then go back to the meeting room and turn the projector off."
  tasks:
    - "taking Take s | theme=the notebook | source=off the meeting table"
    - "placing put s | theme=it->the notebook | goal=on my desk"
    - "motion go s | goal=to the meeting room"
    - "switching turn s | theme=the projector | state=off"
  note: "world=office; style=typed"
- id: hs-0193
  text: "Hey, quick one: is the lamp on in the bedroom?"
  tasks:
    - "check_state is s | theme=the lamp | state=on | location=in the bedroom"
  note: "world=apartment; style=typed; pure question (as hcv-0141 for the place after the state)"
- id: hs-0194
  text: "so um i need the uh the folder the blue one it's in the filing cabinet i think or maybe on sam's desk can you bring it"
  tasks:
    - "check_state 's c | theme=it | location=in the filing cabinet | location=on sam's desk"
    - "bringing bring dp | theme=it"
  note: "world=office; style=asr; 'i need the folder the blue one' before the request is context; open case: the hedge names two places split by 'i think or maybe', so it has two location arguments instead of one coordinated span"
- id: hs-0195
  text: "Before the guests arrive, turn on the lights in the dining room, close the blinds in the living room, and bring the extra chairs up from the basement."
  tasks:
    - "switching turn s | state=on | theme=the lights | location=in the dining room"
    - "closing close s | theme=the blinds | location=in the living room"
    - "bringing bring s | theme=the extra chairs | source=from the basement"
  note: "world=other; style=typed; 'Before the guests arrive' only says when"
- id: hs-0196
  text: "Bring the keys to Grandma."
  tasks:
    - "bringing Bring s | theme=the keys | beneficiary=to Grandma"
  note: "world=apartment; style=typed"
- id: hs-0197
  text: "Move to the left a bit. More. OK, stop."
  tasks:
    - "motion Move s | direction=to the left"
  note: "world=office; style=typed; relative motion: direction=to the left, amount 'a bit' left out (as ha-0211 'Move a bit to the left'); 'More.' continues it and 'OK, stop.' is an interruption (as hb 'Stop, that's enough'): no tasks"
- id: hs-0198
  text: "robot first put the mug in the cupboard and after that uh close the cupboard and then come back to me"
  tasks:
    - "placing put s | theme=the mug | goal=in the cupboard"
    - "closing close s | theme=the cupboard"
    - "motion come s | goal=to me"
  note: "world=apartment; style=asr"
- id: hs-0199
  text: "I'm stuck on a call. Go find Sam and give him the report from the printer tray."
  tasks:
    - "motion Go s"
    - "searching find s | theme=Sam"
    - "bringing give s | beneficiary=him->Sam | theme=the report | source=from the printer tray"
  note: "world=office; style=typed; 'go find': go is a motion of its own; find and give with no failure clause: sequential"
- id: hs-0200
  text: "Could you see whether my notebook is on the desk in the bedroom? If so bring it, if not try the bedside table."
  tasks:
    - "check_state see c | theme=my notebook | location=on the desk in the bedroom"
    - "bringing bring dp | theme=it->my notebook"
    - "searching try dn | location=the bedside table"
  note: "world=apartment; style=typed"
- id: hs-0201
  text: "hey buddy can you go into the garage and flip on the space heater i'm gonna be working out there"
  tasks:
    - "motion go s | goal=into the garage"
    - "switching flip s | state=on | theme=the space heater"
  note: "world=other; style=asr; the reason is context"
- id: hs-0202
  text: "the mug in the meeting room, take it back to the kitchenette"
  tasks:
    - "bringing take s | theme=it | goal=to the kitchenette"
  note: "world=office; style=typed; open case: left-dislocated topic 'the mug in the meeting room' is no argument; the pronoun is the theme, unresolved; take to a place is bringing"
- id: hs-0203
  text: "Shut the wardrobe and the bedroom drawer, please."
  tasks:
    - "closing Shut s | theme=the wardrobe and the bedroom drawer"
  note: "world=apartment; style=typed"
- id: hs-0204
  text: "uh can you uh switch the printer on"
  tasks:
    - "switching switch s | theme=the printer | state=on"
  note: "world=office; style=asr"
- id: hs-0205
  text: "Tom says the juice is in the fridge but I don't believe him. Check, and if it's there bring it to me, otherwise bring the milk."
  tasks:
    - "check_state Check c"
    - "check_state 's c | theme=it | location=there"
    - "bringing bring dp | theme=it | beneficiary=to me"
    - "bringing bring dn | theme=the milk"
  note: "world=apartment; style=typed; 'Tom says the juice is in the fridge but I don't believe him' is reported context (as hcv-0070); open case: the bare 'Check' tests that claim, so it is a conditional check_state with no argument, and 'if it's there' merges into it; the juice is named only in the context, so the pronouns are unresolved"
- id: hs-0206
  text: "the fish food is on the shelf above the tank, bring it to lily's room pls"
  tasks:
    - "bringing bring s | theme=it | goal=to lily's room"
  note: "world=other; style=typed; a plain statement of where the food is: context"
- id: hs-0207
  text: "um robot can you go to the bathroom and open the cabinet"
  tasks:
    - "motion go s | goal=to the bathroom"
    - "opening open s | theme=the cabinet"
  note: "world=apartment; style=asr"
- id: hs-0208
  text: "grab teh milk from the fidge, my coffee's too strong"
  tasks:
    - "bringing grab s | theme=teh milk | source=from the fidge"
  note: "world=office; style=typed; open case: no beneficiary (taking by the surface rule), but 'my coffee's too strong' says the milk is wanted by the speaker: bringing (as he-0093 reads grab by meaning); typos teh/fidge"
- id: hs-0209
  text: "Turn right and go straight to the kitchen."
  tasks:
    - "motion Turn s | direction=right"
    - "motion go s | direction=straight | goal=to the kitchen"
  note: "world=apartment; style=typed; 'Turn right': direction=right; 'go straight to the kitchen': direction=straight plus the goal (as ha-0262 'go straight down the hallway': direction=straight, path)"
- id: hs-0210
  text: "hey robot so um could you like put the marker and the notebook back on the whiteboard shelf after the meeting's over"
  tasks:
    - "placing put s | theme=the marker and the notebook | goal=on the whiteboard shelf"
  note: "world=office; style=asr; 'after the meeting's over' only says when (an after-clause about an event)"
- id: hs-0211
  text: "fetch me a water bottle"
  tasks:
    - "bringing fetch s | beneficiary=me | theme=a water bottle"
  note: "world=apartment; style=typed"
- id: hs-0212
  text: "Maria needs the stapler and a folder at her desk. Grab them from the open space."
  tasks:
    - "bringing Grab s | theme=them | source=from the open space"
  note: "world=office; style=typed; open case: 'Maria needs the stapler and a folder at her desk' before a request is context (as hd-0093); the request 'Grab them' is to bring them to her desk, so it is bringing (as hs-0063); 'them' names context objects, unresolved"
- id: hs-0213
  text: "so um the baby's sleeping can you like turn off the tv in the den and uh close the blinds too"
  tasks:
    - "switching turn s | state=off | theme=the tv | location=in the den"
    - "closing close s | theme=the blinds"
  note: "world=other; style=asr; 'the baby's sleeping' is a plain statement: context"
- id: hs-0214
  text: "Check if the kitchen drawer's open. If it is, shut it before someone bangs their head on it."
  tasks:
    - "check_state Check c | theme=the kitchen drawer | state=open"
    - "check_state is c | theme=it->the kitchen drawer"
    - "closing shut dp | theme=it->the kitchen drawer"
  note: "world=apartment; style=typed; 'If it is' merges; the before-clause is a reason"
- id: hs-0215
  text: "sam's parcel is at reception, drop it off at his desk on your way back"
  tasks:
    - "placing drop s | theme=it | goal=at his desk"
  note: "world=office; style=typed; a plain statement of where the parcel is: context"
- id: hs-0216
  text: "uh grab grab the apple from the counter and the um the juice and bring them to tom"
  tasks:
    - "taking grab s | theme=the apple | source=from the counter"
    - "bringing bring s | theme=them | beneficiary=to tom"
  note: "world=apartment; style=asr; open case: 'and the um the juice' is a second object after the source (as ha-0254, only the first object is the theme); 'them' covers both objects, so it is not resolved to one (as the ha 'them refers to both objects')"
- id: hs-0217
  text: "could you please have a look in the supply cupboard for a marker, the ones in the meeting room are all dead"
  tasks:
    - "searching look s | location=in the supply cupboard | theme=a marker"
  note: "world=office; style=typed; 'have a look for': look is the lexical unit; the dead markers are context"
- id: hs-0218
  text: "bring teh laptop to teh sofa pls, the charger cable is already there"
  tasks:
    - "bringing bring s | theme=teh laptop | goal=to teh sofa"
  note: "world=apartment; style=typed; the charger cable is context"
- id: hs-0219
  text: "Open the garden shed, wheel out the lawn mower and leave it by the garage."
  tasks:
    - "opening Open s | theme=the garden shed"
    - "taking wheel s | theme=the lawn mower"
    - "placing leave s | theme=it->the lawn mower | goal=by the garage"
  note: "world=other; style=typed; open case: 'wheel out' gets the mower out of the shed, no goal: taking (as 'take out the clothes'); the place comes with the leave"
- id: hs-0220
  text: "back up back up stop"
  tasks:
    - "motion back s | direction=up"
  note: "world=apartment; style=asr; relative motion, repeated: one task, direction=up (the particle next to the first 'back', as in hs-0017); the final 'stop' ends the motion: an interruption, no task (as hb 'Stop, that's enough')"
- id: hs-0221
  text: "um so is the light in office a on or off can you check"
  tasks:
    - "check_state is s | theme=the light in office a | state=on"
  note: "world=office; style=asr; open case: an alternative question 'on or off' is one test; the state is 'on' (answering it answers the question); the trailing 'can you check' asks for that same test and is not a second task"
- id: hs-0222
  text: "I think Anna borrowed my red mug. It might be in her room, or in the kitchen. Find it and bring it to me please."
  tasks:
    - "check_state be c | theme=It | location=in her room, or in the kitchen"
    - "searching Find dp | theme=it"
    - "bringing bring dp | theme=it | beneficiary=to me"
  note: "world=apartment; style=typed; 'I think Anna borrowed my red mug' is what another person did: context; 'It might be ...' is a hedge with two places, the requests as its positive branch"
- id: hs-0223
  text: "Put the report in the filing cabinet, and close it when you're done."
  tasks:
    - "placing Put s | theme=the report | goal=in the filing cabinet"
    - "closing close s | theme=it"
  note: "world=office; style=typed; 'when you're done' only says when; 'it' is the cabinet inside the goal: no co-reference"
- id: hs-0224
  text: "robot robot the the smoke alarm is beeping can you um open the kitchen window"
  tasks:
    - "opening open s | theme=the kitchen window"
  note: "world=other; style=asr; the beeping alarm is context"
- id: hs-0225
  text: "Go into the living room and pick up whatever book is on the coffee table, then shelve it on the bookshelf, and switch off the TV while you're in there."
  tasks:
    - "motion Go s | goal=into the living room"
    - "taking pick s | theme=whatever book is on the coffee table"
    - "placing shelve s | theme=it->whatever book is on the coffee table | goal=on the bookshelf"
    - "switching switch s | state=off | theme=the TV"
  note: "world=apartment; style=typed; open case: the free relative 'whatever book is on the coffee table' is the whole theme (its copula is not a test); 'while you're in there' only says when"
- id: hs-0226
  text: "I left my keycard somewhere. Reception maybe? Look for it. If you can't find it, bring me Li's, she said I could borrow it."
  tasks:
    - "searching Look c | theme=it"
    - "searching find c | theme=it"
    - "bringing bring dn | beneficiary=me | theme=Li's"
  note: "world=office; style=typed; 'I left my keycard somewhere' is context; open case: 'Reception maybe?' is a hedge with no verb, so no task; restated failure merges; 'she said I could borrow it' is context"
- id: hs-0227
  text: "hey robot uh can you bring grandma to the no i mean bring grandma's book to her she's in the living room"
  tasks:
    - "bringing bring@2 s | theme=grandma's book | beneficiary=to her"
  note: "world=apartment; style=asr; self-correction: only the corrected request counts; 'she's in the living room' is context"
- id: hs-0228
  text: "turn off the coffee machine"
  tasks:
    - "switching turn s | state=off | theme=the coffee machine"
  note: "world=office; style=typed"
- id: hs-0229
  text: "As long as nobody's in the upstairs bathroom, go in and switch off the exhaust fan."
  tasks:
    - "check_state 's c | theme=nobody | location=in the upstairs bathroom"
    - "motion go dp"
    - "switching switch dp | state=off | theme=the exhaust fan"
  note: "world=other; style=typed; 'nobody' as the tested theme with positive dependents (as hb 'Switch on the radio if nobody is sleeping'); 'go in': particle, no goal"
- id: hs-0230
  text: "Go forward a meter then spin around."
  tasks:
    - "motion Go s | direction=forward"
    - "motion spin s | direction=around"
  note: "world=apartment; style=typed; relative motion: direction=forward (the distance 'a meter' left out, like the amount in ha-0211) and direction=around"
- id: hs-0231
  text: "uh so when sam comes in could you give him the notebook from the meeting room he wanted to look at the notes"
  tasks:
    - "bringing give s | beneficiary=him | theme=the notebook | source=from the meeting room"
  note: "world=office; style=asr; 'when sam comes in' is a temporal trigger on a person: no test; the last clause is context"
- id: hs-0232
  text: "Turn the lamp on, I'm reading in bed."
  tasks:
    - "switching Turn s | theme=the lamp | state=on"
  note: "world=apartment; style=typed"
- id: hs-0233
  text: "pls go 2 the print room n grab whatever's in the printer tray, bring it to maria"
  tasks:
    - "motion go s | goal=2 the print room"
    - "taking grab s | theme=whatever's in the printer tray"
    - "bringing bring s | theme=it->whatever's in the printer tray | beneficiary=to maria"
  note: "world=office; style=typed; chat style: '2' for 'to' is the goal's preposition, 'n' for 'and'; the free relative is the whole theme (as hs-0225)"
- id: hs-0234
  text: "I've got my hands full with groceries, open the fridge and the cupboard for me."
  tasks:
    - "opening open s | theme=the fridge and the cupboard | beneficiary=for me"
  note: "world=apartment; style=typed; coordinated themes under one verb; the groceries are context"
- id: hs-0235
  text: "robot come to the meeting room"
  tasks:
    - "motion come s | goal=to the meeting room"
  note: "world=office; style=asr"
- id: hs-0236
  text: "Once the dishwasher's finished, unload the mugs into the cabinet above the sink."
  tasks:
    - "check_state 's c | theme=the dishwasher | state=finished"
    - "placing unload dp | theme=the mugs | goal=into the cabinet above the sink"
  note: "world=other; style=typed; 'Once X is finished' is a state test (as he-0067); open case: 'unload X into Y' ends with the mugs in the cabinet: placing with a goal"
- id: hs-0237
  text: "okay so like if the tv is on turn it off and if it's off then um turn on the radio instead because grandma wants some noise"
  tasks:
    - "check_state is c | theme=the tv | state=on"
    - "switching turn dp | theme=it->the tv | state=off"
    - "check_state 's c | theme=it->the tv | state=off"
    - "switching turn dp | state=on | theme=the radio"
  note: "world=apartment; style=asr; two conditions with opposite states on the tv: no merge; the reason is context"
- id: hs-0238
  text: "can u bring teh stapler to maria's desk asap"
  tasks:
    - "bringing bring s | theme=teh stapler | goal=to maria's desk"
  note: "world=office; style=typed"
- id: hs-0239
  text: "Did I leave the bathroom cabinet open? Check, and close it if I did, the kids can reach the medicine in there."
  tasks:
    - "check_state leave c | theme=the bathroom cabinet | state=open"
    - "check_state Check c"
    - "closing close dp | theme=it->the bathroom cabinet"
  note: "world=apartment; style=typed; open case: the yes/no question 'Did I leave the bathroom cabinet open?' asks whether the cabinet is open, so it is a test (lexical unit: its predicate 'leave'), not first-person context; the bare 'Check' restates it and merges; 'if I did' carries no task (as 'if we do'); the last clause is context"
- id: hs-0240
  text: "um hi could you uh fetch me the marker from the whiteboard shelf in the meeting room"
  tasks:
    - "bringing fetch s | beneficiary=me | theme=the marker | source=from the whiteboard shelf in the meeting room"
  note: "world=office; style=asr"
- id: hs-0241
  text: "radio on"
  tasks:
    - "switching on s | theme=radio | state=on"
  note: "world=apartment; style=typed; open case: verbless command; the state word is the lexical unit and the state argument"
- id: hs-0242
  text: "Head to office B and open Li's drawer."
  tasks:
    - "motion Head s | goal=to office B"
    - "opening open s | theme=Li's drawer"
  note: "world=office; style=typed"
- id: hs-0243
  text: "robot robot can you bring me my tablet i'm in the playroom please please"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my tablet"
  note: "world=other; style=asr; 'i'm in the playroom' is context"
- id: hs-0244
  text: "I spilled coffee on my notebook. Grab a towel from the bathroom and bring it to the desk in the bedroom, and also move the laptop off the desk so it doesn't get wet."
  tasks:
    - "taking Grab s | theme=a towel | source=from the bathroom"
    - "bringing bring s | theme=it->a towel | goal=to the desk in the bedroom"
    - "taking move s | theme=the laptop | source=off the desk"
  note: "world=apartment; style=typed; first sentence is context; 'and also' starts another unconditional task; open case: 'move X off Y' with no destination removes an object from a place: taking with a source"
- id: hs-0245
  text: "In case the supply cupboard is open, close it on your way past."
  tasks:
    - "check_state is c | theme=the supply cupboard | state=open"
    - "closing close dp | theme=it->the supply cupboard"
  note: "world=office; style=typed; 'on your way past' only says when"
- id: hs-0246
  text: "uh where did i put my um my pen can you look on the desk"
  tasks:
    - "searching look s | location=on the desk"
  note: "world=apartment; style=asr; 'where did i put my pen' is a wh-question answered by the request: no task"
- id: hs-0247
  text: "Grab the parcel from reception and take it to the meeting room. If the meeting room's busy, leave it on Li's desk instead."
  tasks:
    - "taking Grab s | theme=the parcel | source=from reception"
    - "bringing take dn | theme=it->the parcel | goal=to the meeting room"
    - "check_state 's c | theme=the meeting room | state=busy"
    - "placing leave dp | theme=it->the parcel | goal=on Li's desk"
  note: "world=office; style=typed; 'instead' makes the earlier take the task done when the condition fails (as the ha 'instead' example); the grab happens in any case"
- id: hs-0248
  text: "put the medicine on the bedside table for grandma, she takes it before bed"
  tasks:
    - "placing put s | theme=the medicine | goal=on the bedside table | beneficiary=for grandma"
  note: "world=apartment; style=typed; the habit is context"
- id: hs-0249
  text: "Go out to the garden and bring in the cushions from the patio chairs, it's about to pour."
  tasks:
    - "motion Go s | goal=to the garden"
    - "bringing bring s | theme=the cushions | source=from the patio chairs"
  note: "world=other; style=typed; 'bring in': the particle is no argument (as hcv-0174); the weather is context"
- id: hs-0250
  text: "Turn around and go back to the laundry room."
  tasks:
    - "motion Turn s | direction=around"
    - "motion go s | goal=to the laundry room"
  note: "world=other; style=typed; 'Turn around' is relative motion: direction=around (ha-0221); 'go back to the laundry room' has only the goal, 'back' unmarked (as ha-0146 'go back to the living room')"
- id: hs-0251
  text: "hey so uh i'm gonna be in the meeting room all afternoon so could you like bring my laptop my charger and uh the notebook in there"
  tasks:
    - "bringing bring s | theme=my laptop my charger and uh the notebook | goal=in there"
  note: "world=office; style=asr; first clause is context; a three-item list with a filler inside is one theme; 'in there' names the meeting room of the context, unresolved"
- id: hs-0252
  text: "Bring Anna's phone to her. If you can't find it, check the bedroom and the kitchen, and if it's not in either, just tell her you couldn't find it."
  tasks:
    - "bringing Bring s | theme=Anna's phone | beneficiary=to her"
    - "searching find c | theme=it->Anna's phone"
    - "searching check dn | location=the bedroom and the kitchen"
    - "check_state 's c | theme=it->Anna's phone | location=in either"
  note: "world=apartment; style=typed; restated failure after a bringing task (as hs-0134); 'if it's not in either' is a new location test whose only branch is telling (not a task type), so it has no dependents; the second 'find' is reported speech"
- id: hs-0253
  text: "open the office fridge"
  tasks:
    - "opening open s | theme=the office fridge"
  note: "world=office; style=typed"
- id: hs-0254
  text: "so so robot i i want the uh the kettle turned off and then um put the mug on the table"
  tasks:
    - "switching turned s | theme=the kettle | state=off"
    - "placing put s | theme=the mug | goal=on the table"
  note: "world=apartment; style=asr; open case: 'i want the kettle turned off' is a request; the participle 'turned' is the switching lexical unit"
- id: hs-0255
  text: "pls bring me a coupl of markers frm the metting room"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a coupl of markers | source=frm the metting room"
  note: "world=office; style=typed; typos coupl/frm/metting"
- id: hs-0256
  text: "Close the garage door if it's open. If it's closed, never mind, just come back inside."
  tasks:
    - "closing Close dp | theme=the garage door"
    - "check_state 's c | theme=it->the garage door | state=open"
    - "check_state 's c | theme=it->the garage door | state=closed"
    - "motion come dp | goal=inside"
  note: "world=other; style=typed; the second test has the opposite state: a condition of its own (no merge) whose positive branch is the come; 'never mind' carries no task"
- id: hs-0257
  text: "Pick up the pen from the floor by the sofa and put it in the kitchen drawer."
  tasks:
    - "taking Pick s | theme=the pen | source=from the floor by the sofa"
    - "placing put s | theme=it->the pen | goal=in the kitchen drawer"
  note: "world=apartment; style=typed"
- id: hs-0258
  text: "um is maria's is maria in her office can you check"
  tasks:
    - "check_state is@2 s | theme=maria | location=in her office"
  note: "world=office; style=asr; 'is maria's' is a false start; pure question, the trailing 'can you check' asks for the same test (as hs-0221)"
- id: hs-0259
  text: "uh go to the bathroom"
  tasks:
    - "motion go s | goal=to the bathroom"
  note: "world=apartment; style=asr"
- id: hs-0260
  text: "Go to the kitchenette. If the coffee machine's off, turn it on. Then take two mugs to the meeting room. Once you're done, come find me at reception."
  tasks:
    - "motion Go s | goal=to the kitchenette"
    - "check_state 's c | theme=the coffee machine | state=off"
    - "switching turn dp | theme=it->the coffee machine | state=on"
    - "bringing take s | theme=two mugs | goal=to the meeting room"
    - "motion come s"
    - "searching find s | theme=me | location=at reception"
  note: "world=office; style=typed; 'Then' in a new sentence ends the branch; 'Once you're done' only says when; 'come find me' as hcv-0027"
- id: hs-0261
  text: "robot uh could you turn the air con no no the heater on in the living room it's cold"
  tasks:
    - "switching turn s | theme=the heater | state=on | location=in the living room"
  note: "world=other; style=asr; self-correction of the theme; the cold is context"
- id: hs-0262
  text: "Are the keys on the shoe rack? Just look, don't move them."
  tasks:
    - "check_state Are s | theme=the keys | location=on the shoe rack"
  note: "world=apartment; style=typed; open case: pure question; 'Just look' asks for that same test (not a second task) and 'don't move them' is a negated request: no task"
- id: hs-0263
  text: "Is the parcel still sitting at reception? If so, haul it to the print room, it's paper supplies."
  tasks:
    - "check_state Is c | theme=the parcel | location=at reception"
    - "bringing haul dp | theme=it->the parcel | goal=to the print room"
  note: "world=office; style=typed; question as condition, bare 'if so'; 'still sitting at reception' tests a location (posture verb, no state argument); the last clause is context"
- id: hs-0264
  text: "hey buddy can you uh spin around like a full circle my kid wants to see"
  tasks:
    - "motion spin s | direction=around"
  note: "world=apartment; style=asr; relative motion: direction=around; 'like a full circle' is an amount, left out (as 'all the way' in hb-0010); the reason is context"
- id: hs-0265
  text: "put the stapler in li's drawer so people stop borrowing it"
  tasks:
    - "placing put s | theme=the stapler | goal=in li's drawer"
  note: "world=office; style=typed"
- id: hs-0266
  text: "Can you grab me the notebook off the bookshelf? No, wait, the book, the one with the red cover."
  tasks:
    - "bringing grab s | beneficiary=me | theme=the book | source=off the bookshelf"
  note: "world=apartment; style=typed; self-correction of the theme ('the notebook' becomes 'the book'); the appositive description is left out of the span"
- id: hs-0267
  text: "Turn on the sprinklers in the back garden, and switch them off again after ten minutes."
  tasks:
    - "switching Turn s | state=on | theme=the sprinklers | location=in the back garden"
    - "switching switch s | theme=them->the sprinklers | state=off"
  note: "world=other; style=typed; 'after ten minutes' only says when"
- id: hs-0268
  text: "um grandma's asleep on the sofa so can you uh turn the tv off and um and the the lamp no the light in the hallway"
  tasks:
    - "switching turn s | theme=the tv | state=off"
  note: "world=apartment; style=asr; 'grandma's asleep on the sofa' is a plain statement: context; open case: 'and the the lamp no the light in the hallway' adds a self-corrected second object without a verb (elided, as hc-0035): not a task"
- id: hs-0269
  text: "Fetch Sam's mug from his desk, rinse... never mind, just take it to the kitchenette."
  tasks:
    - "bringing Fetch s | theme=Sam's mug | source=from his desk"
    - "bringing take s | theme=it->Sam's mug | goal=to the kitchenette"
  note: "world=office; style=typed; 'rinse... never mind' is withdrawn (and not a task type)"
- id: hs-0270
  text: "okay robot listen um go to reception wait there and when the parcel shows up bring it to me"
  tasks:
    - "motion go s | goal=to reception"
    - "bringing bring s | theme=it | beneficiary=to me"
  note: "world=office; style=asr; waiting is not a task type; 'when the parcel shows up' is an event trigger: no test (as hs-0076), so the parcel is no argument and 'it' is unresolved"
- id: hs-0271
  text: "open the cupboard"
  tasks:
    - "opening open s | theme=the cupboard"
  note: "world=apartment; style=typed"
- id: hs-0272
  text: "Get the laptop from the meeting room and put it on the shared desk."
  tasks:
    - "taking Get s | theme=the laptop | source=from the meeting room"
    - "placing put s | theme=it->the laptop | goal=on the shared desk"
  note: "world=office; style=typed"
- id: hs-0273
  text: "um hey so dad wants the uh the remote for the garage door can you bring it out to the car"
  tasks:
    - "bringing bring s | theme=it | goal=to the car"
  note: "world=other; style=asr; 'dad wants the remote for the garage door' is context; 'bring it out to X': the goal is 'to the car'"
- id: hs-0274
  text: "Tom keeps hiding the coffee. Have a look in the cupboard and the kitchen drawer, and if you find it bring it to the counter."
  tasks:
    - "searching look c | location=in the cupboard and the kitchen drawer"
    - "searching find c | theme=it"
    - "bringing bring dp | theme=it@2 | goal=to the counter"
  note: "world=apartment; style=typed; first sentence is context; 'have a look' then 'if you find it' merges into the look (as the ha phone-on-the-sofa example)"
- id: hs-0275
  text: "uh can you power down the projector in the meeting room we're done"
  tasks:
    - "switching power s | state=down | theme=the projector | location=in the meeting room"
  note: "world=office; style=asr"
- id: hs-0276
  text: "i need my keys and my phone, i'm late!! bring them to the front door"
  tasks:
    - "bringing bring s | theme=them | goal=to the front door"
  note: "world=apartment; style=typed; 'i need my keys and my phone' before the request is context"
- id: hs-0277
  text: "Once Maria's done with the stapler, bring it back to my desk."
  tasks:
    - "check_state 's c | theme=Maria | state=done"
    - "bringing bring dp | theme=it | goal=to my desk"
  note: "world=office; style=typed; 'Once X is done' is a copula state test (as 'When the pasta is ready'); 'with the stapler' is no role, so 'it' is unresolved"
- id: hs-0278
  text: "swich on teh tv and find the remot"
  tasks:
    - "switching swich s | state=on | theme=teh tv"
    - "searching find s | theme=the remot"
  note: "world=apartment; style=typed; typos swich/teh/remot"
- id: hs-0279
  text: "is the back porch light on"
  tasks:
    - "check_state is s | theme=the back porch light | state=on"
  note: "world=other; style=typed; pure question: one check_state, sequential"
- id: hs-0280
  text: "robot um could you move forward a bit and and then turn left"
  tasks:
    - "motion move s | direction=forward"
    - "motion turn s | direction=left"
  note: "world=apartment; style=asr; relative motion: direction=forward (amount 'a bit' left out, ha-0211) and direction=left"
- id: hs-0281
  text: "Please bring the marker and the notebook from the meeting room to Maria's desk, and if Maria isn't there, leave them on the reception desk for her."
  tasks:
    - "bringing bring s | theme=the marker and the notebook | source=from the meeting room | goal=to Maria's desk"
    - "check_state is c | theme=Maria | location=there->to Maria's desk"
    - "placing leave dn | theme=them->the marker and the notebook | goal=on the reception desk | beneficiary=for her->Maria"
  note: "world=office; style=typed; the bring happens in any case; the person test after it carries the else branch"
- id: hs-0282
  text: "Unless Anna's using it, bring the laptop to the living room."
  tasks:
    - "check_state 's c | theme=Anna | state=using"
    - "bringing bring dn | theme=the laptop | goal=to the living room"
  note: "world=apartment; style=typed; sentence-initial unless (as hcv-0116 'Unless Ryan is still sleeping'); the 'it' of 'using it' points forward to the laptop and is no role"
- id: hs-0283
  text: "hey robot can you uh open the supply cupboard and and look for a folder"
  tasks:
    - "opening open s | theme=the supply cupboard"
    - "searching look s | theme=a folder"
  note: "world=office; style=asr"
- id: hs-0284
  text: "The kids left the basement light on again. Kill it, and shut the basement door on the way up."
  tasks:
    - "switching Kill s | theme=it"
    - "closing shut s | theme=the basement door"
  note: "world=other; style=typed; first sentence is context (what others did); 'Kill it' switches off with no state word (as hb 'Kill the lights'); 'on the way up' only says when"
- id: hs-0285
  text: "put the board games back in the hall closet thanks"
  tasks:
    - "placing put s | theme=the board games | goal=in the hall closet"
  note: "world=other; style=asr"
- id: hs-0286
  text: "First fetch the folder from Maria's desk, then take it to the print room and leave it next to the printer."
  tasks:
    - "bringing fetch s | theme=the folder | source=from Maria's desk"
    - "bringing take s | theme=it->the folder | goal=to the print room"
    - "placing leave s | theme=it->the folder | goal=next to the printer"
  note: "world=office; style=typed"
- id: hs-0287
  text: "um so like i need the water bottle from the fridge no wait the one on the counter the fridge one's too cold"
  tasks:
    - "bringing need s | beneficiary=i | theme=the one on the counter"
  note: "world=apartment; style=asr; 'i need X' with no other request is the request (as hb 'I need my glasses'); self-correction: the corrected theme counts and the withdrawn source goes; the last clause is context"
- id: hs-0288
  text: "go stand by the whiteboard shelf in the meeting room"
  tasks:
    - "motion go s | goal=by the whiteboard shelf in the meeting room"
  note: "world=office; style=typed; 'go stand by X' as 'Go wait in the hallway' (hb): standing is not a task type, the place is the goal of go"
- id: hs-0289
  text: "If Grandma's in the bedroom, turn the lamp on for her. If she's in the living room, turn on the tv instead."
  tasks:
    - "check_state 's c | theme=Grandma | location=in the bedroom"
    - "switching turn dp | theme=the lamp | state=on | beneficiary=for her->Grandma"
    - "check_state 's c | theme=she->Grandma | location=in the living room"
    - "switching turn dp | state=on | theme=the tv"
  note: "world=apartment; style=typed; two conditions with different places: no merge; 'instead' here belongs to a positive branch of its own"
- id: hs-0290
  text: "hey um can you check on the uh the oven is it still on"
  tasks:
    - "check_state check s | theme=the oven | state=on@2"
  note: "world=other; style=asr; open case: 'check on the oven, is it still on' is one test governed by check; the question restates it and is not a second task"
- id: hs-0291
  text: "bring the folder to sam's desk asap, hes waitng"
  tasks:
    - "bringing bring s | theme=the folder | goal=to sam's desk"
  note: "world=office; style=typed; 'hes waitng' is context"
- id: hs-0292
  text: "Swing by the bathroom on your way and bring me the medicine from the shelf."
  tasks:
    - "motion Swing s | goal=by the bathroom"
    - "bringing bring s | beneficiary=me | theme=the medicine | source=from the shelf"
  note: "world=apartment; style=typed"
- id: hs-0293
  text: "Turn right, go down the hall and stop in front of office B."
  tasks:
    - "motion Turn s | direction=right"
    - "motion go s | path=down the hall"
    - "motion stop s | goal=in front of office B."
  note: "world=office; style=typed; 'Turn right' is relative motion: direction=right; 'down the hall' is a path, marked as in ha-0262 ('go straight down the hallway': path); spaCy makes 'B.' one token, so the goal span ends with the full stop"
- id: hs-0294
  text: "hey buddy uh can you open the bedroom drawer and grab me a pen"
  tasks:
    - "opening open s | theme=the bedroom drawer"
    - "bringing grab s | beneficiary=me | theme=a pen"
  note: "world=apartment; style=asr"
- id: hs-0295
  text: "Don't turn the coffee machine off yet, Sam still wants a cup. Just bring me the milk from the fridge."
  tasks:
    - "bringing bring s | beneficiary=me | theme=the milk | source=from the fridge"
  note: "world=office; style=typed; the negated request is no task; the reason is context"
- id: hs-0296
  text: "someone is knocking, go see who is at the side door but dont open it"
  tasks:
    - "motion go s"
    - "check_state see s | theme=who | location=at the side door"
  note: "world=other; style=typed; the knocking is context; open case: 'see who is at the side door' is a wh-check, annotated as one check_state with 'who' as the theme; 'dont open it' is a negated request: no task"
- id: hs-0297
  text: "Bring the blender from the pantry to the kitchen counter, and if it's not in the pantry it's probably in the dishwasher."
  tasks:
    - "bringing Bring s | theme=the blender | source=from the pantry | goal=to the kitchen counter"
    - "check_state 's c | theme=it->the blender | location=in the pantry"
    - "check_state 's c | theme=it->the blender | location=in the dishwasher"
  note: "world=other; style=typed; the failure clause restates the source place; the hedge ('probably') in its else branch is a conditional of its own (as the ha 'second hedge as the else branch'), with no task depending on it"
- id: hs-0298
  text: "robot turn off the uh the lamp not the fan just the lamp"
  tasks:
    - "switching turn s | state=off | theme=the lamp"
  note: "world=apartment; style=asr; 'not the fan just the lamp' only confirms the theme"
- id: hs-0299
  text: "When you pass by the kitchenette, check the coffee machine. If it's on and nobody's around, switch it off."
  tasks:
    - "check_state check c | theme=the coffee machine"
    - "check_state 's c | theme=it->the coffee machine | state=on"
    - "check_state 's c | theme=nobody | location=around"
    - "switching switch dp | theme=it->the coffee machine | state=off"
  note: "world=office; style=typed; 'When you pass by the kitchenette' only says when; 'if it's on' merges into the check; 'nobody' as the theme with positive dependents (as hs-0229); a conjunction of two conditions: the graph rules hang the switch under the nearer one only (as he-0148)"
- id: hs-0300
  text: "so um li said there's a charger in her drawer can you take it out and uh give it to maria"
  tasks:
    - "taking take s | theme=it"
    - "bringing give s | theme=it | beneficiary=to maria"
  note: "world=office; style=asr; 'li said there's a charger in her drawer' is reported context, so the pronouns are unresolved"
- id: hs-0301
  text: "Bring the coffee to the living room."
  tasks:
    - "bringing Bring s | theme=the coffee | goal=to the living room"
  note: "world=apartment; style=typed"
- id: hs-0302
  text: "Sam's laptop is on the user desk. Carry it over to the meeting room and set it down next to the projector."
  tasks:
    - "bringing Carry s | theme=it | goal=to the meeting room"
    - "placing set s | theme=it | goal=next to the projector"
  note: "world=office; style=typed; a plain statement of where the laptop is: context"
- id: hs-0303
  text: "uh hello robot um my grandson set you up um i'd like the kettle on please for my tea"
  tasks:
    - "switching like s | theme=the kettle | state=on"
  note: "world=apartment; style=asr; 'my grandson set you up' is context; open case: 'i'd like the kettle on' is the request with no switching verb; the main verb 'like' is the lexical unit (as hb 'I need my glasses': need); 'for my tea' is a purpose, not a person served"
- id: hs-0304
  text: "hey so um check if the office fridge is closed and if it's not close it and uh then bring my mug from the counter"
  tasks:
    - "check_state check c | theme=the office fridge | state=closed"
    - "check_state 's c | theme=it->the office fridge"
    - "closing close dn | theme=it->the office fridge"
    - "bringing bring s | theme=my mug | source=from the counter"
  note: "world=office; style=asr; 'if it's not' restates and merges; 'and uh then' (speech, no comma) ends the branch as ', and then' does"
- id: hs-0305
  text: "Grab the remote, then the book from the coffee table, and bring both to grandma in the bedroom."
  tasks:
    - "taking Grab s | theme=the remote"
    - "bringing bring s | theme=both | beneficiary=to grandma | goal=in the bedroom"
  note: "world=apartment; style=typed; open case: 'then the book from the coffee table' repeats the grab without its verb (gapping): no task of its own (as the elided second object of hc-0035); 'both' covers two objects, unresolved"
- id: hs-0306
  text: "Sam's coming in late today, so leave his laptop where it is but put the stapler back on his desk."
  tasks:
    - "placing put s | theme=the stapler | goal=on his desk"
  note: "world=office; style=typed; 'leave his laptop where it is' asks for no action (as ha-0292)"
- id: hs-0307
  text: "Hand Uncle Rob the TV remote, he is in the recliner in the den."
  tasks:
    - "bringing Hand s | beneficiary=Uncle Rob | theme=the TV remote"
  note: "world=other; style=typed; where he is is context"
- id: hs-0308
  text: "i cant find my keycard anywehre, can u serch the open space"
  tasks:
    - "searching serch s | location=the open space"
  note: "world=office; style=typed; what the speaker cannot do is context (as hcv-0265); typos anywehre/serch"
- id: hs-0309
  text: "um so first turn off the radio and um then after that uh turn on the tv and and bring the remote to me"
  tasks:
    - "switching turn s | state=off | theme=the radio"
    - "switching turn s | state=on | theme=the tv"
    - "bringing bring s | theme=the remote | beneficiary=to me"
  note: "world=apartment; style=asr"
- id: hs-0310
  text: "Go to the meeting room and turn the projector on. If it doesn't come on, bring the marker instead and we'll use the whiteboard."
  tasks:
    - "motion Go s | goal=to the meeting room"
    - "switching turn c | theme=the projector | state=on"
    - "bringing bring dn | theme=the marker"
  note: "world=office; style=typed; the switching is the condition (its success is the outcome, as hcv-0220); 'If it doesn't come on' restates its failure and carries no task, like 'if that doesn't work'; 'instead' and the last clause add nothing"
- id: hs-0311
  text: "hey robot can you like um take the trash out to the uh the bin by the garage"
  tasks:
    - "bringing take s | theme=the trash | goal=to the uh the bin by the garage"
  note: "world=other; style=asr; 'take X out to PLACE' is bringing; the filler stays inside the goal span"
- id: hs-0312
  text: "Tom, not you. Robot, get me the juice."
  tasks:
    - "bringing get s | beneficiary=me | theme=the juice"
  note: "world=apartment; style=typed; 'Tom, not you' is talk"
- id: hs-0313
  text: "Could you swing by reception and drop off this mug on the reception desk, then pop into the kitchenette and open the fridge for Sam?"
  tasks:
    - "motion swing s | goal=by reception"
    - "placing drop s | theme=this mug | goal=on the reception desk"
    - "motion pop s | goal=into the kitchenette"
    - "opening open s | theme=the fridge | beneficiary=for Sam"
  note: "world=office; style=typed"
- id: hs-0314
  text: "the lamp in the bedroom, turn it off when anna falls asleep"
  tasks:
    - "switching turn s | theme=it | state=off"
  note: "world=apartment; style=typed; left-dislocated topic 'the lamp in the bedroom' is no argument; the pronoun is the theme, unresolved; 'when anna falls asleep' is a temporal trigger on a person: no test"
- id: hs-0315
  text: "um robot stop stop turn around you're going the wrong way"
  tasks:
    - "motion turn s | direction=around"
  note: "world=office; style=asr; 'stop stop' is an interruption: no task; 'turn around' is relative motion: direction=around (ha-0221); the reason is context"
- id: hs-0316
  text: "Look for the remote in the bedroom. It's not in the living room, I already checked."
  tasks:
    - "searching Look s | theme=the remote | location=in the bedroom"
  note: "world=apartment; style=typed; a negative statement of fact is context, not a condition (as hc-0078)"
- id: hs-0317
  text: "Li's drawer is open, close it please."
  tasks:
    - "closing close s | theme=it"
  note: "world=office; style=typed; a plain statement ('Li's drawer is open') is context"
- id: hs-0318
  text: "so um could you uh put the keys in the bedroom drawer so the kids don't take them"
  tasks:
    - "placing put s | theme=the keys | goal=in the bedroom drawer"
  note: "world=apartment; style=asr"
- id: hs-0319
  text: "Bring the folder, the stapler and a marker to the meeting room. If you can only find two of them that's fine."
  tasks:
    - "bringing Bring s | theme=the folder, the stapler and a marker | goal=to the meeting room"
  note: "world=office; style=typed; open case: 'If you can only find two of them that's fine' only relaxes the request (no robot task depends on it, as 'if you can't, never mind'): no task"
- id: hs-0320
  text: "Please, the mug is dirty, take to kitchen and put on counter."
  tasks:
    - "bringing take s | goal=to kitchen"
    - "placing put s | goal=on counter"
  note: "world=apartment; style=typed; 'the mug is dirty' is a plain statement: context; the objects of take and put are elided: no theme"
- id: hs-0321
  text: "Is the printer on? i sent something 5 min ago and nothing came out"
  tasks:
    - "check_state Is s | theme=the printer | state=on"
  note: "world=office; style=typed; pure question followed by context"
- id: hs-0322
  text: "hey robot go to the living room and uh wait by the sofa"
  tasks:
    - "motion go s | goal=to the living room"
  note: "world=apartment; style=asr; waiting is not a task type"
- id: hs-0323
  text: "Pick up the paper from the printer tray and put it back in the supply cupboard."
  tasks:
    - "taking Pick s | theme=the paper | source=from the printer tray"
    - "placing put s | theme=it->the paper | goal=in the supply cupboard"
  note: "world=office; style=typed"
- id: hs-0324
  text: "Forget the lemonade, bring me the iced tea from the garage fridge instead."
  tasks:
    - "bringing bring s | beneficiary=me | theme=the iced tea | source=from the garage fridge"
  note: "world=other; style=typed; 'Forget the lemonade' withdraws an earlier request: no task"
- id: hs-0325
  text: "uh could you could you bring the lunchbox to the meeting room i'm eating during the meeting"
  tasks:
    - "bringing bring s | theme=the lunchbox | goal=to the meeting room"
  note: "world=office; style=asr"
- id: hs-0326
  text: "Open the bathroom cabinet and check if there's any medicine left. If there isn't, close it and come tell me."
  tasks:
    - "opening Open s | theme=the bathroom cabinet"
    - "check_state check c | theme=any medicine"
    - "check_state is c"
    - "closing close dn | theme=it->the bathroom cabinet"
    - "motion come dn"
  note: "world=apartment; style=typed; 'If there isn't' restates with no argument and merges; 'come tell me': come is motion, telling is no task (as hcv-0134)"
- id: hs-0327
  text: "um go to office b"
  tasks:
    - "motion go s | goal=to office b"
  note: "world=office; style=asr"
- id: hs-0328
  text: "bring tom his galsses pls"
  tasks:
    - "bringing bring s | beneficiary=tom | theme=his galsses"
  note: "world=apartment; style=typed"
- id: hs-0329
  text: "If the dog's water bowl is empty, bring it to the kitchen sink."
  tasks:
    - "check_state is c | theme=the dog's water bowl | state=empty"
    - "bringing bring dp | theme=it->the dog's water bowl | goal=to the kitchen sink"
  note: "world=other; style=typed; same construction as he-0068 in e_blind.yaml (only the owner differs)"
- id: hs-0330
  text: "hey um after you've switched off the printer uh head over to the kitchenette and bring me my mug and then you know come back to my desk"
  tasks:
    - "switching switched s | state=off | theme=the printer"
    - "motion head s | goal=to the kitchenette"
    - "bringing bring s | beneficiary=me | theme=my mug"
    - "motion come s | goal=to my desk"
  note: "world=office; style=asr; 'after you've switched off X' is a task done first (as hcv-0109)"
