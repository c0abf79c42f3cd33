# Hand-written corpus G: how people who never read the conventions talk to a home
# robot. Phrasal and everyday verbs the other files rarely show ("step into",
# "head over to", "snatch", "haul ... over", "drop ... off", "set down", "hang up",
# "power down", "reboot", "pop the kettle on", "chuck", "fire up", "kill the
# lights"); telegraphic and transcribed speech (lower case, no punctuation, no
# determiners, fillers "um" / "uh" / "like", vocatives, repeated words, commands
# run together without a connective); typos as people type them; long run-on
# requests where a condition governs only its own clause ("and also", "because
# ...", "after that", "oh and"); stacked where-from / where-to phrases.
# Conventions decided here: an object's current place written without "from"
# ("the cup on the shelf in the hallway") is its location, the whole stacked
# phrase one span; "from ..." is the source; a stacked where-to phrase is one
# goal. A typo'd word is labelled as written. Fillers, vocatives and "because
# I want ..." reasons carry no task.
# Markup: see decomplex_bt/corpus/README.md and docs/annotation.md.
- id: hg-0001
  text: "step into the garage and grab me the tape measure"
  tasks:
    - "motion step s | goal=into the garage"
    - "bringing grab s | beneficiary=me | theme=the tape measure"
- id: hg-0002
  text: "Head over to the balcony and check whether the sliding door is locked."
  tasks:
    - "motion Head s | goal=to the balcony"
    - "check_state check s | theme=the sliding door | state=locked"
- id: hg-0003
  text: "Snatch the ball from under the couch before the dog gets it."
  tasks:
    - "taking Snatch s | theme=the ball | source=from under the couch"
  note: "the before-clause only says when"
- id: hg-0004
  text: "haul the laundry basket over to me"
  tasks:
    - "bringing haul s | theme=the laundry basket | beneficiary=to me"
- id: hg-0005
  text: "Drop the towel off on the chair in the bathroom."
  tasks:
    - "placing Drop s | theme=the towel | goal=on the chair in the bathroom"
  note: "stacked where-to phrase: one goal"
- id: hg-0006
  text: "set down the box next to the recycling bin please"
  tasks:
    - "placing set s | theme=the box | goal=next to the recycling bin"
- id: hg-0007
  text: "Could you hang up my coat? It's dripping wet."
  tasks:
    - "placing hang s | theme=my coat"
  note: "the remark about the coat is context"
- id: hg-0008
  text: "power down the heater in the office"
  tasks:
    - "switching power s | state=down | theme=the heater | location=in the office"
- id: hg-0009
  text: "reboot the router, the wifi is dead again"
  tasks:
    - "switching reboot s | theme=the router"
  note: "reboot is switching with no state word; the wifi remark is context"
- id: hg-0010
  text: "pop the kettle on love"
  tasks:
    - "switching pop s | theme=the kettle | state=on"
  note: "'love' is a vocative"
- id: hg-0011
  text: "chuck this in the bin"
  tasks:
    - "placing chuck s | theme=this | goal=in the bin"
- id: hg-0012
  text: "fire up the fan in the kids room its boiling in there"
  tasks:
    - "switching fire s | state=up | theme=the fan | location=in the kids room"
- id: hg-0013
  text: "kill the lights in the living room"
  tasks:
    - "switching kill s | theme=the lights | location=in the living room"
- id: hg-0014
  text: "Nip out to the shed and fetch the hedge trimmer."
  tasks:
    - "motion Nip s | goal=to the shed"
    - "bringing fetch s | theme=the hedge trimmer"
- id: hg-0015
  text: "lug the watering can over to the tomatoes"
  tasks:
    - "bringing lug s | theme=the watering can | goal=to the tomatoes"
- id: hg-0016
  text: "Toss the dirty socks into the laundry hamper."
  tasks:
    - "placing Toss s | theme=the dirty socks | goal=into the laundry hamper"
- id: hg-0017
  text: "Shut off the iron, I think I left it on."
  tasks:
    - "switching Shut s | state=off | theme=the iron"
  note: "what the speaker did is context, no hedge to test"
- id: hg-0018
  text: "flip the porch light on"
  tasks:
    - "switching flip s | theme=the porch light | state=on"
- id: hg-0019
  text: "Stroll over to the greenhouse and see if the vent is open."
  tasks:
    - "motion Stroll s | goal=to the greenhouse"
    - "check_state see s | theme=the vent | state=open"
- id: hg-0020
  text: "pull the clean sheets out of the dryer"
  tasks:
    - "taking pull s | theme=the clean sheets | source=out of the dryer"
- id: hg-0021
  text: "Stick the leftovers in the fridge, would you?"
  tasks:
    - "placing Stick s | theme=the leftovers | goal=in the fridge"
- id: hg-0022
  text: "crank up the heating in the bathroom"
  tasks:
    - "switching crank s | state=up | theme=the heating | location=in the bathroom"
- id: hg-0023
  text: "Unplug the toaster and stash it in the cupboard."
  tasks:
    - "switching Unplug s | theme=the toaster"
    - "placing stash s | theme=it->the toaster | goal=in the cupboard"
- id: hg-0024
  text: "hunt down my car keys, they were in my jacket earlier"
  tasks:
    - "searching hunt s | theme=my car keys"
  note: "where they were earlier is context, not a hedge"
- id: hg-0025
  text: "Dash upstairs and grab the baby monitor off the dresser."
  tasks:
    - "motion Dash s"
    - "taking grab s | theme=the baby monitor | source=off the dresser"
  note: "'upstairs' is a direction, not a core role: left out"
- id: hg-0026
  text: "Pass me the salt from the dining table."
  tasks:
    - "bringing Pass s | beneficiary=me | theme=the salt | source=from the dining table"
- id: hg-0027
  text: "bung the wet towels in the washer"
  tasks:
    - "placing bung s | theme=the wet towels | goal=in the washer"
- id: hg-0028
  text: "Wander into the study and look for my reading glasses."
  tasks:
    - "motion Wander s | goal=into the study"
    - "searching look s | theme=my reading glasses"
- id: hg-0029
  text: "switch the telly off at the wall"
  tasks:
    - "switching switch s | theme=the telly | state=off"
  note: "'at the wall' says how: no core role"
- id: hg-0030
  text: "Lay the picnic blanket out on the lawn."
  tasks:
    - "placing Lay s | theme=the picnic blanket | goal=on the lawn"
- id: hg-0031
  text: "Ferry these plates over to the sink."
  tasks:
    - "bringing Ferry s | theme=these plates | goal=to the sink"
- id: hg-0032
  text: "scoop up the lego off the rug in the playroom"
  tasks:
    - "taking scoop s | theme=the lego | source=off the rug in the playroom"
- id: hg-0033
  text: "Hop over to the laundry room and start the dryer."
  tasks:
    - "motion Hop s | goal=to the laundry room"
    - "switching start s | theme=the dryer"
- id: hg-0034
  text: "Lock the back door before you head out."
  tasks:
    - "closing Lock s | theme=the back door"
  note: "the time clause carries no task"
- id: hg-0035
  text: "Unlock the side gate for the gardener."
  tasks:
    - "opening Unlock s | theme=the side gate | beneficiary=for the gardener"
- id: hg-0036
  text: "mute the speaker in the kitchen"
  tasks:
    - "switching mute s | theme=the speaker | location=in the kitchen"
- id: hg-0037
  text: "Tuck the charger into my backpack."
  tasks:
    - "placing Tuck s | theme=the charger | goal=into my backpack"
- id: hg-0038
  text: "Fish the remote out from between the sofa cushions."
  tasks:
    - "taking Fish s | theme=the remote | source=from between the sofa cushions"
- id: hg-0039
  text: "roll over to the front door and open the door for the delivery guy"
  tasks:
    - "motion roll s | goal=to the front door"
    - "opening open s | theme=the door | beneficiary=for the delivery guy"
- id: hg-0040
  text: "Shove the boxes under the stairs."
  tasks:
    - "placing Shove s | theme=the boxes | goal=under the stairs"
- id: hg-0041
  text: "fetch cup from kitchen"
  tasks:
    - "bringing fetch s | theme=cup | source=from kitchen"
  note: "telegraphic: no determiners"
- id: hg-0042
  text: "chuck me the remote"
  tasks:
    - "bringing chuck s | beneficiary=me | theme=the remote"
- id: hg-0043
  text: "robot go to garage"
  tasks:
    - "motion go s | goal=to garage"
- id: hg-0044
  text: "hey buddy grab me a beer from the fridge"
  tasks:
    - "bringing grab s | beneficiary=me | theme=a beer | source=from the fridge"
- id: hg-0045
  text: "um can you uh turn off the the lamp"
  tasks:
    - "switching turn s | state=off | theme=the lamp"
  note: "fillers and a repeated word inside the theme phrase are left out of it"
- id: hg-0046
  text: "go in the hallway switch the light on then come back to me"
  tasks:
    - "motion go s | goal=in the hallway"
    - "switching switch s | theme=the light | state=on"
    - "motion come s | goal=to me"
  note: "commands run together without a connective"
- id: hg-0047
  text: "so I was thinking could you like bring the laundry up to my room"
  tasks:
    - "bringing bring s | theme=the laundry | goal=to my room"
- id: hg-0048
  text: "okay robot open garage door"
  tasks:
    - "opening open s | theme=garage door"
- id: hg-0049
  text: "plese brng me the watter bottle from the kitchn"
  tasks:
    - "bringing brng s | beneficiary=me | theme=the watter bottle | source=from the kitchn"
  note: "typos labelled as written"
- id: hg-0050
  text: "trun on teh radio"
  tasks:
    - "switching trun s | state=on | theme=teh radio"
- id: hg-0051
  text: "um kids shoes in the hall put them on the rack"
  tasks:
    - "placing put s | theme=them | goal=on the rack"
  note: "the fronted noun phrase is no argument"
- id: hg-0052
  text: "take plates to sink"
  tasks:
    - "bringing take s | theme=plates | goal=to sink"
- id: hg-0053
  text: "uh robot um find my phone"
  tasks:
    - "searching find s | theme=my phone"
- id: hg-0054
  text: "switch fan off"
  tasks:
    - "switching switch s | theme=fan | state=off"
- id: hg-0055
  text: "close window bedroom"
  tasks:
    - "closing close s | theme=window | location=bedroom"
  note: "telegraphic place without a preposition"
- id: hg-0056
  text: "hey robot hey can you come here"
  tasks:
    - "motion come s | goal=here"
- id: hg-0057
  text: "go kitchen get the the milk bring it here"
  tasks:
    - "motion go s | goal=kitchen"
    - "taking get s | theme=the milk"
    - "bringing bring s | theme=it->the milk | goal=here"
- id: hg-0058
  text: "like put the keys on the hook by the door yeah"
  tasks:
    - "placing put s | theme=the keys | goal=on the hook by the door"
- id: hg-0059
  text: "cn you opn the curtans in the lounge"
  tasks:
    - "opening opn s | theme=the curtans | location=in the lounge"
- id: hg-0060
  text: "look for teh scissors in the craft drawer"
  tasks:
    - "searching look s | theme=teh scissors | location=in the craft drawer"
- id: hg-0061
  text: "clsoe the fridge door plz"
  tasks:
    - "closing clsoe s | theme=the fridge door"
- id: hg-0062
  text: "cheers mate can you grab the post from the doormat"
  tasks:
    - "taking grab s | theme=the post | source=from the doormat"
- id: hg-0063
  text: "um so the the lamp by the bed can you switch it on"
  tasks:
    - "switching switch s | theme=it | state=on"
  note: "the fronted noun phrase is no argument; the pronoun carries the theme"
- id: hg-0064
  text: "robot stop the washing machine"
  tasks:
    - "switching stop s | theme=the washing machine"
- id: hg-0065
  text: "bring me teh charger it's prob on the desk in the office"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=teh charger"
    - "check_state 's c | theme=it->teh charger | location=on the desk in the office"
  note: "a hedged location statement after the request is its condition"
- id: hg-0066
  text: "get the ladder out of garage put it by the apple tree"
  tasks:
    - "taking get s | theme=the ladder | source=out of garage"
    - "placing put s | theme=it->the ladder | goal=by the apple tree"
- id: hg-0067
  text: "go to the bathroom and um check if the tap is dripping"
  tasks:
    - "motion go s | goal=to the bathroom"
    - "check_state check s | theme=the tap | state=dripping"
- id: hg-0068
  text: "okay so like first go to the kids room and close the window"
  tasks:
    - "motion go s | goal=to the kids room"
    - "closing close s | theme=the window"
- id: hg-0069
  text: "wheres my wallet find it"
  tasks:
    - "searching find s | theme=it"
  note: "the question is no request of its own: its task is the find"
- id: hg-0070
  text: "yo robot switch the xbox off now"
  tasks:
    - "switching switch s | theme=the xbox | state=off"
- id: hg-0071
  text: "put mug in dishwasher"
  tasks:
    - "placing put s | theme=mug | goal=in dishwasher"
- id: hg-0072
  text: "hey robot take the rubbish out to the bins"
  tasks:
    - "bringing take s | theme=the rubbish | goal=to the bins"
- id: hg-0073
  text: "can you bring me my my glasses please"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my glasses"
- id: hg-0074
  text: "turn on the light in the garage turn off the one in the hall"
  tasks:
    - "switching turn s | state=on | theme=the light | location=in the garage"
    - "switching turn s | state=off | theme=the one | location=in the hall"
- id: hg-0075
  text: "open the blinds make some light in here"
  tasks:
    - "opening open s | theme=the blinds"
- id: hg-0076
  text: "hmm where did I put the tv remote could you look for it"
  tasks:
    - "searching look s | theme=it"
- id: hg-0077
  text: "turn bathroom light off please"
  tasks:
    - "switching turn s | theme=bathroom light | state=off"
- id: hg-0078
  text: "swich off the hairdryer in the bathrom"
  tasks:
    - "switching swich s | state=off | theme=the hairdryer | location=in the bathrom"
- id: hg-0079
  text: "bring the basket from the laundry room to the bedroom"
  tasks:
    - "bringing bring s | theme=the basket | source=from the laundry room | goal=to the bedroom"
- id: hg-0080
  text: "I need the stapler from the shelf in the office next to the printer"
  tasks:
    - "bringing need s | beneficiary=I | theme=the stapler | source=from the shelf in the office next to the printer"
  note: "a stated need is a bringing request; stacked where-from phrase is one source"
- id: hg-0081
  text: "hey robot so I was thinking could you check if there's any bread in the bread bin and if there is bring me two slices and also switch on the toaster because I want toast and after that turn off the radio if it's still on and then come back to the lounge"
  tasks:
    - "check_state check c | theme=any bread | location=in the bread bin"
    - "check_state is c"
    - "bringing bring dp | beneficiary=me | theme=two slices"
    - "switching switch s | state=on | theme=the toaster"
    - "switching turn dp | state=off | theme=the radio"
    - "check_state 's c | theme=it->the radio | state=on"
    - "motion come s | goal=to the lounge"
  note: "run-on (seven tasks, the most an example has): each condition governs only its own clause; 'and also', 'because', 'after that'"
- id: hg-0082
  text: "okay so um first pop into the garage and see if the freezer door is shut if it isnt shut it and oh and bring me a bag of peas from the freezer"
  tasks:
    - "motion pop s | goal=into the garage"
    - "check_state see c | theme=the freezer door | state=shut"
    - "check_state is@2 c | theme=it->the freezer door"
    - "closing shut dn | theme=it->the freezer door"
    - "bringing bring s | beneficiary=me | theme=a bag of peas | source=from the freezer"
  note: "'oh and' starts a new request outside the branch"
- id: hg-0083
  text: "could you water, no wait, just fetch the watering can from the shed and leave it by the back door"
  tasks:
    - "bringing fetch s | theme=the watering can | source=from the shed"
    - "placing leave s | theme=it->the watering can | goal=by the back door"
  note: "watering is no task type; the self-correction keeps only the fetch"
- id: hg-0084
  text: "Can you bring me the mug on the shelf in the hallway?"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the mug | location=on the shelf in the hallway"
  note: "the object's place without 'from' is its location, one stacked span"
- id: hg-0085
  text: "put the vase next to the sofa on the little table"
  tasks:
    - "placing put s | theme=the vase | location=next to the sofa | goal=on the little table"
  note: "'next to the sofa' says where the vase stands now: its location"
- id: hg-0086
  text: "Switch on the lamp to the right of the armchair."
  tasks:
    - "switching Switch s | state=on | theme=the lamp | location=to the right of the armchair"
- id: hg-0087
  text: "grab the book on the floor next to my bed and put it on the shelf above the desk"
  tasks:
    - "taking grab s | theme=the book | location=on the floor next to my bed"
    - "placing put s | theme=it->the book | goal=on the shelf above the desk"
- id: hg-0088
  text: "take the towels from the rack behind the bathroom door to the laundry room"
  tasks:
    - "bringing take s | theme=the towels | source=from the rack behind the bathroom door | goal=to the laundry room"
- id: hg-0089
  text: "look for my earrings in the little box on the dresser in my bedroom"
  tasks:
    - "searching look s | theme=my earrings | location=in the little box on the dresser in my bedroom"
- id: hg-0090
  text: "bring the cushion from the bench on the balcony to the living room"
  tasks:
    - "bringing bring s | theme=the cushion | source=from the bench on the balcony | goal=to the living room"
- id: hg-0091
  text: "turn off the lamp on the desk in the office and close the window behind the desk"
  tasks:
    - "switching turn s | state=off | theme=the lamp | location=on the desk in the office"
    - "closing close s | theme=the window | location=behind the desk"
- id: hg-0092
  text: "if the kettle's boiled pour, no, just bring me a cup of tea, and turn the oven on either way"
  tasks:
    - "check_state 's c | theme=the kettle | state=boiled"
    - "bringing bring dp | beneficiary=me | theme=a cup of tea"
    - "switching turn s | theme=the oven | state=on"
- id: hg-0093
  text: "robot if the dog is in the garden close the gate and if he's inside open the back door for him"
  tasks:
    - "check_state is c | theme=the dog | location=in the garden"
    - "closing close dp | theme=the gate"
    - "check_state 's c | theme=he->the dog | location=inside"
    - "opening open dp | theme=the back door | beneficiary=for him->the dog"
  note: "two conditions, each with its own dependent"
- id: hg-0094
  text: "wash, um, no, put the dirty cups in the sink and then hoover, no forget it, just switch the dishwasher on"
  tasks:
    - "placing put s | theme=the dirty cups | goal=in the sink"
    - "switching switch s | theme=the dishwasher | state=on"
  note: "washing and hoovering are no task types"
- id: hg-0095
  text: "go upstairs check the baby is asleep and if she is switch off the night light and come back down"
  tasks:
    - "motion go s"
    - "check_state check c | theme=the baby | state=asleep"
    - "check_state is c | theme=she->the baby"
    - "switching switch dp | state=off | theme=the night light"
    - "motion come dp"
  note: "'and' after the branch continues it; 'come back down' has no core role"
- id: hg-0096
  text: "Bring me the scissors, they're probably in the drawer under the microwave, and after that put the tape back in the office."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the scissors"
    - "check_state 're c | theme=they->the scissors | location=in the drawer under the microwave"
    - "placing put s | theme=the tape | goal=in the office"
- id: hg-0097
  text: "ok so could you turn on the heater in the conservatory because grandma is coming and also like open the curtains in there"
  tasks:
    - "switching turn s | state=on | theme=the heater | location=in the conservatory"
    - "opening open s | theme=the curtains | location=in there->in the conservatory"
  note: "the because-clause gives a reason, no task"
- id: hg-0098
  text: "fetch the paddling pool from the garage and if the hose is in the shed bring that too and after that shut the garage door"
  tasks:
    - "bringing fetch s | theme=the paddling pool | source=from the garage"
    - "check_state is c | theme=the hose | location=in the shed"
    - "bringing bring dp | theme=that->the hose"
    - "closing shut s | theme=the garage door"
- id: hg-0099
  text: "hey buddy um if the printer in the office is jammed just switch it off otherwise print, no, just leave it"
  tasks:
    - "check_state is c | theme=the printer in the office | state=jammed"
    - "switching switch dp | theme=it->the printer in the office | state=off"
  note: "printing is no task type and 'leave it' is no task"
- id: hg-0100
  text: "Could you head down to the basement, switch the dehumidifier on, and if the light is on down there turn it off on your way out?"
  tasks:
    - "motion head s | goal=to the basement"
    - "switching switch s | theme=the dehumidifier | state=on"
    - "check_state is c | theme=the light | state=on"
    - "switching turn dp | theme=it->the light | state=off"
- id: hg-0101
  text: "bring the ironing board up from the cellar and set it down in the bedroom next to the wardrobe"
  tasks:
    - "bringing bring s | theme=the ironing board | source=from the cellar"
    - "placing set s | theme=it->the ironing board | goal=in the bedroom next to the wardrobe"
- id: hg-0102
  text: "oh and if you pass the bathroom shut the window in there its freezing"
  tasks:
    - "closing shut s | theme=the window | location=in there"
  note: "'if you pass the bathroom' only says when: no task, no condition"
- id: hg-0103
  text: "can you grab the bike pump off the workbench in the garage and bring it out to the driveway"
  tasks:
    - "taking grab s | theme=the bike pump | source=off the workbench in the garage"
    - "bringing bring s | theme=it->the bike pump | goal=to the driveway"
- id: hg-0104
  text: "robot shut the garage door its letting the cold in"
  tasks:
    - "closing shut s | theme=the garage door"
- id: hg-0105
  text: "um is the car boot open could you check"
  tasks:
    - "check_state is s | theme=the car boot | state=open"
  note: "the question is the check; 'could you check' asks for the same test, not a second one"
- id: hg-0106
  text: "plz put teh garden chairs back in the shed"
  tasks:
    - "placing put s | theme=teh garden chairs | goal=in the shed"
- id: hg-0107
  text: "switch on the sprinkler in the back garden for like ten minutes"
  tasks:
    - "switching switch s | state=on | theme=the sprinkler | location=in the back garden"
- id: hg-0108
  text: "go out to the patio and bring the cushions in before it rains"
  tasks:
    - "motion go s | goal=to the patio"
    - "bringing bring s | theme=the cushions | goal=in"
- id: hg-0109
  text: "find the trowel its somewhere in the veg patch"
  tasks:
    - "searching find s | theme=the trowel"
  note: "the plain statement after the request is context (no hedge, no condition)"
- id: hg-0110
  text: "if the bird feeder is empty bring me the seed bag from the shed"
  tasks:
    - "check_state is c | theme=the bird feeder | state=empty"
    - "bringing bring dp | beneficiary=me | theme=the seed bag | source=from the shed"
- id: hg-0111
  text: "close the greenhouse door and the side window too"
  tasks:
    - "closing close s | theme=the greenhouse door and the side window"
  note: "coordinated themes: one task, coordination splits it"
- id: hg-0112
  text: "hey robot can u fetch my laptop from the study i left it on the chair"
  tasks:
    - "bringing fetch s | theme=my laptop | source=from the study"
  note: "what the speaker did is context"
- id: hg-0113
  text: "turn the monitor off in the office and put my mug in the kitchen sink"
  tasks:
    - "switching turn s | theme=the monitor | state=off | location=in the office"
    - "placing put s | theme=my mug | goal=in the kitchen sink"
- id: hg-0114
  text: "put the printer on please"
  tasks:
    - "switching put s | theme=the printer | state=on"
- id: hg-0115
  text: "switch teh printer on and bring me the pages when its done"
  tasks:
    - "switching switch s | theme=teh printer | state=on"
    - "bringing bring s | beneficiary=me | theme=the pages"
  note: "'when its done' only says when"
- id: hg-0116
  text: "locate the usb stick it might be in the top drawer of the desk"
  tasks:
    - "searching locate dp | theme=the usb stick"
    - "check_state be c | theme=it->the usb stick | location=in the top drawer of the desk"
  note: "hedge after the request"
- id: hg-0117
  text: "Power off the laptop in the study, then shut the study door."
  tasks:
    - "switching Power s | state=off | theme=the laptop | location=in the study"
    - "closing shut s | theme=the study door"
- id: hg-0118
  text: "deliver this letter to mum shes in the office"
  tasks:
    - "bringing deliver s | theme=this letter | beneficiary=to mum"
  note: "where mum is: context"
- id: hg-0119
  text: "tidy up, um, I mean pick up the toys off the floor in the kids room and put them in the toy box"
  tasks:
    - "taking pick s | theme=the toys | source=off the floor in the kids room"
    - "placing put s | theme=them->the toys | goal=in the toy box"
  note: "tidying is no task type; the self-correction says what is meant"
- id: hg-0120
  text: "turn the night light on in emmas room"
  tasks:
    - "switching turn s | theme=the night light | state=on | location=in emmas room"
- id: hg-0121
  text: "if the kids are asleep kill the tv in the playroom"
  tasks:
    - "check_state are c | theme=the kids | state=asleep"
    - "switching kill dp | theme=the tv | location=in the playroom"
- id: hg-0122
  text: "bring the teddy from the car to jacks bed"
  tasks:
    - "bringing bring s | theme=the teddy | source=from the car | goal=to jacks bed"
- id: hg-0123
  text: "robot robot close the window in the nursery"
  tasks:
    - "closing close s | theme=the window | location=in the nursery"
- id: hg-0124
  text: "hand the colouring book to lily and, uh, find her crayons"
  tasks:
    - "bringing hand s | theme=the colouring book | beneficiary=to lily"
    - "searching find s | theme=her crayons"
- id: hg-0125
  text: "get the bath towel off the radiator and hang it on the hook behind the door"
  tasks:
    - "taking get s | theme=the bath towel | source=off the radiator"
    - "placing hang s | theme=it->the bath towel | goal=on the hook behind the door"
- id: hg-0126
  text: "turn off the extractor fan in the bathroom"
  tasks:
    - "switching turn s | state=off | theme=the extractor fan | location=in the bathroom"
- id: hg-0127
  text: "could you fetch a new toilet roll from the cupboard on the landing"
  tasks:
    - "bringing fetch s | theme=a new toilet roll | source=from the cupboard on the landing"
- id: hg-0128
  text: "is the bath tap still running if so turn it off"
  tasks:
    - "check_state is c | theme=the bath tap | state=running"
    - "switching turn dp | theme=it->the bath tap | state=off"
- id: hg-0129
  text: "um the shower head thing just bring me the spare one from under the sink"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the spare one | source=from under the sink"
- id: hg-0130
  text: "open bathroom window"
  tasks:
    - "opening open s | theme=bathroom window"
- id: hg-0131
  text: "chuck the whites in the washing machine and fire the machine up"
  tasks:
    - "placing chuck s | theme=the whites | goal=in the washing machine"
    - "switching fire s | theme=the machine | state=up"
- id: hg-0132
  text: "take the clothes out of the dryer and bring em up to my room"
  tasks:
    - "taking take s | theme=the clothes | source=out of the dryer"
    - "bringing bring s | theme=em->the clothes | goal=to my room"
- id: hg-0133
  text: "hang the wet jeans on the clothes horse in the laundry"
  tasks:
    - "placing hang s | theme=the wet jeans | goal=on the clothes horse in the laundry"
- id: hg-0134
  text: "is the washer done yet if it is take the stuff out"
  tasks:
    - "check_state is c | theme=the washer | state=done"
    - "check_state is c | theme=it->the washer"
    - "taking take dp | theme=the stuff"
- id: hg-0135
  text: "fold, no, just pile the towels on top of the dryer"
  tasks:
    - "placing pile s | theme=the towels | goal=on top of the dryer"
- id: hg-0136
  text: "laundry basket to the bedroom please take it up"
  tasks:
    - "bringing take s | theme=it | goal=up"
  note: "the fronted noun phrase is no argument; 'up' is where to"
- id: hg-0137
  text: "trun the iron off its in the laundry room"
  tasks:
    - "switching trun s | theme=the iron | state=off"
  note: "the place remark after the request is plain context"
- id: hg-0138
  text: "step out onto the balcony and bring the washing in"
  tasks:
    - "motion step s | goal=onto the balcony"
    - "bringing bring s | theme=the washing | goal=in"
- id: hg-0139
  text: "head out to the balcony and close the sunshade"
  tasks:
    - "motion head s | goal=to the balcony"
    - "closing close s | theme=the sunshade"
- id: hg-0140
  text: "could you switch the fairy lights on out on the balcony"
  tasks:
    - "switching switch s | theme=the fairy lights | state=on | location=on the balcony"
- id: hg-0141
  text: "take the herb pots off the balcony railing its getting windy"
  tasks:
    - "taking take s | theme=the herb pots | source=off the balcony railing"
- id: hg-0142
  text: "shut balcony door"
  tasks:
    - "closing shut s | theme=balcony door"
- id: hg-0143
  text: "bring the ashtray in from the balcony and chuck it in the sink"
  tasks:
    - "bringing bring s | theme=the ashtray | source=from the balcony"
    - "placing chuck s | theme=it->the ashtray | goal=in the sink"
- id: hg-0144
  text: "pop the oven on to two hundred"
  tasks:
    - "switching pop s | theme=the oven | state=on"
- id: hg-0145
  text: "get the butter out the fridge and leave it on the counter to soften"
  tasks:
    - "taking get s | theme=the butter | source=out the fridge"
    - "placing leave s | theme=it->the butter | goal=on the counter"
- id: hg-0146
  text: "bring me a spoon um a teaspoon from the drawer by the sink"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a teaspoon | source=from the drawer by the sink"
  note: "the self-correction inside the theme: the corrected phrase is the theme"
- id: hg-0147
  text: "turn the hob off the pasta's done"
  tasks:
    - "switching turn s | theme=the hob | state=off"
  note: "the remark is context"
- id: hg-0148
  text: "open the fridge n grab me a yoghurt"
  tasks:
    - "opening open s | theme=the fridge"
    - "bringing grab s | beneficiary=me | theme=a yoghurt"
- id: hg-0149
  text: "put teh milk bak in the frige"
  tasks:
    - "placing put s | theme=teh milk | goal=in the frige"
- id: hg-0150
  text: "Could you please set the table, I mean put the plates on the dining table?"
  tasks:
    - "placing put s | theme=the plates | goal=on the dining table"
  note: "'set the table' restated by the speaker: only the put is labelled"
- id: hg-0151
  text: "switch off the kettle its boiled and pour, no, just bring me the teapot"
  tasks:
    - "switching switch s | state=off | theme=the kettle"
    - "bringing bring s | beneficiary=me | theme=the teapot"
- id: hg-0152
  text: "heat up, uh, turn on the microwave for my soup"
  tasks:
    - "switching turn s | state=on | theme=the microwave"
  note: "'heat up' is corrected by the speaker"
- id: hg-0153
  text: "shut the cupboard door above the cooker"
  tasks:
    - "closing shut s | theme=the cupboard door | location=above the cooker"
- id: hg-0154
  text: "go to teh kitchen and fecth the bread knife"
  tasks:
    - "motion go s | goal=to teh kitchen"
    - "bringing fecth s | theme=the bread knife"
- id: hg-0155
  text: "plese check if the oven is stil on"
  tasks:
    - "check_state check s | theme=the oven | state=on"
- id: hg-0156
  text: "serch for my glases in the livng room"
  tasks:
    - "searching serch s | theme=my glases | location=in the livng room"
- id: hg-0157
  text: "cloes the back door and lcok it"
  tasks:
    - "closing cloes s | theme=the back door"
    - "closing lcok s | theme=it->the back door"
- id: hg-0158
  text: "brign the bin bags to the garage"
  tasks:
    - "bringing brign s | theme=the bin bags | goal=to the garage"
- id: hg-0159
  text: "swtich the heater of in the bedroom"
  tasks:
    - "switching swtich s | theme=the heater | state=of | location=in the bedroom"
  note: "'of' typed for 'off' is the state"
- id: hg-0160
  text: "pick up the toy car form the stairs"
  tasks:
    - "taking pick s | theme=the toy car | source=form the stairs"
- id: hg-0161
  text: "opne the windw in the study pls"
  tasks:
    - "opening opne s | theme=the windw | location=in the study"
- id: hg-0162
  text: "bring me my phoen its on the sofa i think"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=my phoen"
    - "check_state its c | location=on the sofa"
  note: "unapostrophed 'its' is one token: the hedge's lexical unit"
- id: hg-0163
  text: "go to the garagge and turn the lihgt off"
  tasks:
    - "motion go s | goal=to the garagge"
    - "switching turn s | theme=the lihgt | state=off"
- id: hg-0164
  text: "can you tunr on the tv for grandpa"
  tasks:
    - "switching tunr s | state=on | theme=the tv | beneficiary=for grandpa"
- id: hg-0165
  text: "put the remtoe back on the coffe table"
  tasks:
    - "placing put s | theme=the remtoe | goal=on the coffe table"
- id: hg-0166
  text: "fnd the dogs lead and bring it to the front door"
  tasks:
    - "searching fnd s | theme=the dogs lead"
    - "bringing bring s | theme=it->the dogs lead | goal=to the front door"
- id: hg-0167
  text: "take out the recyling to the bins outside"
  tasks:
    - "bringing take s | theme=the recyling | goal=to the bins outside"
- id: hg-0168
  text: "if the gate is opne close it"
  tasks:
    - "check_state is c | theme=the gate | state=opne"
    - "closing close dp | theme=it->the gate"
- id: hg-0169
  text: "check wether the back windows are locked"
  tasks:
    - "check_state check s | theme=the back windows | state=locked"
- id: hg-0170
  text: "bring me um a glass of water and a tissue"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a glass of water and a tissue"
- id: hg-0171
  text: "um robot could you like go to the garage and uh see if the car door is locked and if it's not lock it and then oh and bring me the sunglasses from the glovebox"
  tasks:
    - "motion go s | goal=to the garage"
    - "check_state see c | theme=the car door | state=locked"
    - "check_state 's c | theme=it->the car door"
    - "closing lock dn | theme=it->the car door"
    - "bringing bring s | beneficiary=me | theme=the sunglasses | source=from the glovebox"
- id: hg-0172
  text: "ok listen turn off the telly and the lamp in the lounge and then if the back door is open shut it because the cat keeps getting out and after that come find me in the kitchen"
  tasks:
    - "switching turn s | state=off | theme=the telly and the lamp | location=in the lounge"
    - "check_state is c | theme=the back door | state=open"
    - "closing shut dp | theme=it->the back door"
    - "motion come s"
    - "searching find s | theme=me | location=in the kitchen"
  note: "the reason is no task; 'after that' ends the branch"
- id: hg-0173
  text: "hey buddy so when you get a sec can you grab my headphones from the desk in the study and if my charger is there too bring that as well and oh and switch the study light off"
  tasks:
    - "bringing grab s | theme=my headphones | source=from the desk in the study"
    - "check_state is c | theme=my charger | location=there"
    - "bringing bring dp | theme=that->my charger"
    - "switching switch s | theme=the study light | state=off"
  note: "'when you get a sec' only says when; 'oh and' starts a new request"
- id: hg-0174
  text: "right so the plan is you go into the kids room pick up all the dirty clothes off the floor chuck them in the hamper and then if the window's open close it"
  tasks:
    - "motion go s | goal=into the kids room"
    - "taking pick s | theme=all the dirty clothes | source=off the floor"
    - "placing chuck s | theme=them->all the dirty clothes | goal=in the hamper"
    - "check_state 's c | theme=the window | state=open"
    - "closing close dp | theme=it->the window"
- id: hg-0175
  text: "could you check the fridge for eggs and if you find some bring me two and if you don't find any just bring me the bread instead and after that switch the grill on"
  tasks:
    - "searching check c | location=the fridge | theme=eggs"
    - "searching find c | theme=some->eggs"
    - "bringing bring dp | beneficiary=me | theme=two->eggs"
    - "searching find c | theme=any->eggs"
    - "bringing bring dn | beneficiary=me | theme=the bread"
    - "switching switch s | theme=the grill | state=on"
- id: hg-0176
  text: "so um yeah can you put the pizza in the oven and and like when it beeps take it out and put it on the board on the counter"
  tasks:
    - "placing put s | theme=the pizza | goal=in the oven"
    - "taking take s | theme=it->the pizza"
    - "placing put s | theme=it->the pizza | goal=on the board on the counter"
  note: "'when it beeps' only says when"
- id: hg-0177
  text: "go to the office switch on the computer open the window and then come back"
  tasks:
    - "motion go s | goal=to the office"
    - "switching switch s | state=on | theme=the computer"
    - "opening open s | theme=the window"
    - "motion come s"
- id: hg-0178
  text: "grab the mail from the box by the gate bring it to dad in the garden"
  tasks:
    - "taking grab s | theme=the mail | source=from the box by the gate"
    - "bringing bring s | theme=it->the mail | beneficiary=to dad | location=in the garden"
- id: hg-0179
  text: "robot find the cat and if she's in the garage open the cat flap"
  tasks:
    - "searching find s | theme=the cat"
    - "check_state 's c | theme=she->the cat | location=in the garage"
    - "opening open dp | theme=the cat flap"
- id: hg-0180
  text: "turn the lamp off in the lounge turn the heating down and lock the front door im off to bed"
  tasks:
    - "switching turn s | theme=the lamp | state=off | location=in the lounge"
    - "switching turn s | theme=the heating | state=down"
    - "closing lock s | theme=the front door"
- id: hg-0181
  text: "robot um bring me the the big torch from the cupboard under the stairs"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the big torch | source=from the cupboard under the stairs"
- id: hg-0182
  text: "could ya carry the shopping bags in from the car and set them down on the kitchen floor"
  tasks:
    - "bringing carry s | theme=the shopping bags | source=from the car"
    - "placing set s | theme=them->the shopping bags | goal=on the kitchen floor"
- id: hg-0183
  text: "hang my jacket up on the peg in the hall"
  tasks:
    - "placing hang s | theme=my jacket | goal=on the peg in the hall"
- id: hg-0184
  text: "drop the parcel off at number twelve next door"
  tasks:
    - "placing drop s | theme=the parcel | goal=at number twelve next door"
- id: hg-0185
  text: "turn the wifi box off and on again"
  tasks:
    - "switching turn s | theme=the wifi box | state=off"
  note: "'and on again' has no verb of its own"
- id: hg-0186
  text: "restart the tv in the bedroom its frozen"
  tasks:
    - "switching restart s | theme=the tv | location=in the bedroom"
- id: hg-0187
  text: "please boot up the computer in the office for me"
  tasks:
    - "switching boot s | state=up | theme=the computer | location=in the office | beneficiary=for me"
- id: hg-0188
  text: "shut down the laptop and unplug the charger"
  tasks:
    - "switching shut s | state=down | theme=the laptop"
    - "switching unplug s | theme=the charger"
- id: hg-0189
  text: "whack the heating on would you its freezing"
  tasks:
    - "switching whack s | theme=the heating | state=on"
- id: hg-0190
  text: "stash the presents in the wardrobe before the kids see them"
  tasks:
    - "placing stash s | theme=the presents | goal=in the wardrobe"
- id: hg-0191
  text: "nip upstairs and fetch my slippers from under the bed"
  tasks:
    - "motion nip s"
    - "bringing fetch s | theme=my slippers | source=from under the bed"
- id: hg-0192
  text: "scoot over to the window and pull the curtains shut"
  tasks:
    - "motion scoot s | goal=to the window"
    - "closing pull s | theme=the curtains"
- id: hg-0193
  text: "make your way to the utility room and switch the boiler on"
  tasks:
    - "motion make s | goal=to the utility room"
    - "switching switch s | theme=the boiler | state=on"
- id: hg-0194
  text: "swing by the hall and pick up the umbrella from the stand"
  tasks:
    - "motion swing s | goal=by the hall"
    - "taking pick s | theme=the umbrella | source=from the stand"
- id: hg-0195
  text: "clear the mugs off the coffee table and stack them by the sink"
  tasks:
    - "taking clear s | theme=the mugs | source=off the coffee table"
    - "placing stack s | theme=them->the mugs | goal=by the sink"
- id: hg-0196
  text: "dump the peelings in the compost bin at the bottom of the garden"
  tasks:
    - "placing dump s | theme=the peelings | goal=in the compost bin at the bottom of the garden"
- id: hg-0197
  text: "bring my wellies round to the back door"
  tasks:
    - "bringing bring s | theme=my wellies | goal=to the back door"
- id: hg-0198
  text: "pop out to the car and grab the phone charger off the front seat"
  tasks:
    - "motion pop s | goal=to the car"
    - "taking grab s | theme=the phone charger | source=off the front seat"
- id: hg-0199
  text: "seal up the biscuit tin and put it back in the pantry"
  tasks:
    - "closing seal s | theme=the biscuit tin"
    - "placing put s | theme=it->the biscuit tin | goal=in the pantry"
- id: hg-0200
  text: "zip up my suitcase its on the bed"
  tasks:
    - "closing zip s | theme=my suitcase"
- id: hg-0201
  text: "prop the back door open for the cat"
  tasks:
    - "opening prop s | theme=the back door | beneficiary=for the cat"
- id: hg-0202
  text: "slide the patio door shut"
  tasks:
    - "closing slide s | theme=the patio door"
- id: hg-0203
  text: "carry grandmas chair out onto the terrace"
  tasks:
    - "bringing carry s | theme=grandmas chair | goal=onto the terrace"
- id: hg-0204
  text: "rummage through the junk drawer for a lighter"
  tasks:
    - "searching rummage s | location=through the junk drawer | theme=a lighter"
- id: hg-0205
  text: "robot get me cola from fridge"
  tasks:
    - "bringing get s | beneficiary=me | theme=cola | source=from fridge"
- id: hg-0206
  text: "uh go to bedroom close curtains"
  tasks:
    - "motion go s | goal=to bedroom"
    - "closing close s | theme=curtains"
- id: hg-0207
  text: "find keys bring to me"
  tasks:
    - "searching find s | theme=keys"
    - "bringing bring s | beneficiary=to me"
  note: "the object of 'bring' is elided"
- id: hg-0208
  text: "um so yeah bring the uh the blue folder from the office to the dining room"
  tasks:
    - "bringing bring s | theme=the blue folder | source=from the office | goal=to the dining room"
- id: hg-0209
  text: "turn off tv turn on lamp"
  tasks:
    - "switching turn s | state=off | theme=tv"
    - "switching turn s | state=on | theme=lamp"
- id: hg-0210
  text: "hey robot open the front door theres someone at the door"
  tasks:
    - "opening open s | theme=the front door"
- id: hg-0211
  text: "okay robot pick the towel up off the floor hang it on the rail"
  tasks:
    - "taking pick s | theme=the towel | source=off the floor"
    - "placing hang s | theme=it->the towel | goal=on the rail"
- id: hg-0212
  text: "can you like check the back door is it locked"
  tasks:
    - "check_state check s | theme=the back door | state=locked"
  note: "the question repeats the check's content: one task"
- id: hg-0213
  text: "robot uh the garage go there and switch off the light"
  tasks:
    - "motion go s | goal=there"
    - "switching switch s | state=off | theme=the light"
- id: hg-0214
  text: "take the bins out to the curb after that lock the side gate"
  tasks:
    - "bringing take s | theme=the bins | goal=to the curb"
    - "closing lock s | theme=the side gate"
- id: hg-0215
  text: "okay robot go to the garden check if the hose is off if its not turn it off"
  tasks:
    - "motion go s | goal=to the garden"
    - "check_state check c | theme=the hose | state=off"
    - "check_state its c"
    - "switching turn dn | theme=it->the hose | state=off@2"
  note: "unapostrophed 'its' (one token) is the restatement's copula: it merges into the check"
- id: hg-0216
  text: "put teh shoes on the rack take the umbrella to the car"
  tasks:
    - "placing put s | theme=teh shoes | goal=on the rack"
    - "bringing take s | theme=the umbrella | goal=to the car"
- id: hg-0217
  text: "go upstairs open the window in the spare room close the door behind you"
  tasks:
    - "motion go s"
    - "opening open s | theme=the window | location=in the spare room"
    - "closing close s | theme=the door"
- id: hg-0218
  text: "robot robot hey fetch the the ball from the garden the dog wants it"
  tasks:
    - "bringing fetch s | theme=the ball | source=from the garden"
- id: hg-0219
  text: "like can you take the dog bowl fill, no, just put it by the back door"
  tasks:
    - "taking take s | theme=the dog bowl"
    - "placing put s | theme=it->the dog bowl | goal=by the back door"
- id: hg-0220
  text: "um hey buddy i was wondering if you could switch the fan on in my room"
  tasks:
    - "switching switch s | theme=the fan | state=on | location=in my room"
  note: "'I was wondering if you could' is a polite request, no condition"
- id: hg-0221
  text: "bring the hoover from the hall cupboard up to the landing"
  tasks:
    - "bringing bring s | theme=the hoover | source=from the hall cupboard | goal=to the landing"
- id: hg-0222
  text: "robot turn on the the garden lights"
  tasks:
    - "switching turn s | state=on | theme=the garden lights"
- id: hg-0223
  text: "hey so the milk put it back in the fridge its been out all day"
  tasks:
    - "placing put s | theme=it | goal=in the fridge"
  note: "the fronted topic is no argument; the pronoun is the theme"
- id: hg-0224
  text: "Right, could you take the recycling out to the blue bin, and if the lid of the green bin is open, shut it, and oh and after that bring the empty bottles back in."
  tasks:
    - "bringing take s | theme=the recycling | goal=to the blue bin"
    - "check_state is c | theme=the lid of the green bin | state=open"
    - "closing shut dp | theme=it->the lid of the green bin"
    - "bringing bring s | theme=the empty bottles | goal=in"
- id: hg-0225
  text: "so basically I need you to go to the office and see if the printer is on and if it is print, no, just turn it off and also close the blinds in there because the sun is on the screen"
  tasks:
    - "motion go s | goal=to the office"
    - "check_state see c | theme=the printer | state=on"
    - "check_state is c | theme=it->the printer"
    - "switching turn dp | theme=it->the printer | state=off"
    - "closing close s | theme=the blinds | location=in there"
  note: "'and also' starts an unconditional request; the reason is no task"
- id: hg-0226
  text: "Could you go to the playroom, put the blocks back in the tub, and if Max is still awake, switch his night light on and then come back downstairs?"
  tasks:
    - "motion go s | goal=to the playroom"
    - "placing put s | theme=the blocks | goal=in the tub"
    - "check_state is c | theme=Max | state=awake"
    - "switching switch dp | theme=his night light | state=on"
    - "motion come s"
  note: "'and then' ends the branch"
- id: hg-0227
  text: "um ok can you bring me the hammer from the toolbox on the shelf in the garage and if you see the nails in there bring those too oh and switch the garage heater off"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the hammer | source=from the toolbox on the shelf in the garage"
    - "searching see c | theme=the nails | location=in there"
    - "bringing bring dp | theme=those->the nails"
    - "switching switch s | theme=the garage heater | state=off"
- id: hg-0228
  text: "hey robot after you finish the dishes put the clean glasses in the cabinet next to the fridge and then wipe, no, then just turn the kitchen light off"
  tasks:
    - "placing put s | theme=the clean glasses | goal=in the cabinet next to the fridge"
    - "switching turn s | theme=the kitchen light | state=off"
  note: "'after you finish the dishes' says when; washing is no task type"
- id: hg-0229
  text: "Please grab the blanket off the back of the sofa and take it to grandpa in the conservatory, and if he is asleep just lay it over his legs."
  tasks:
    - "taking grab s | theme=the blanket | source=off the back of the sofa"
    - "bringing take s | theme=it->the blanket | beneficiary=to grandpa | location=in the conservatory"
    - "check_state is c | theme=he | state=asleep"
    - "placing lay dp | theme=it->the blanket | goal=over his legs"
- id: hg-0230
  text: "can you turn the sprinkler off if it's still going and um bring the garden chairs into the shed"
  tasks:
    - "switching turn dp | theme=the sprinkler | state=off"
    - "check_state 's c | theme=it->the sprinkler | state=going"
    - "bringing bring s | theme=the garden chairs | goal=into the shed"
- id: hg-0231
  text: "robot first go to the laundry room then check if the dryer is finished and if so take the sheets out and put them on my bed"
  tasks:
    - "motion go s | goal=to the laundry room"
    - "check_state check c | theme=the dryer | state=finished"
    - "taking take dp | theme=the sheets"
    - "placing put dp | theme=them->the sheets | goal=on my bed"
- id: hg-0232
  text: "hey buddy um fetch the cushion from the window seat in the study and grab the throw off the armchair"
  tasks:
    - "bringing fetch s | theme=the cushion | source=from the window seat in the study"
    - "taking grab s | theme=the throw | source=off the armchair"
- id: hg-0233
  text: "Can you put the cereal back on the top shelf of the cupboard to the left of the cooker?"
  tasks:
    - "placing put s | theme=the cereal | goal=on the top shelf of the cupboard to the left of the cooker"
- id: hg-0234
  text: "take the lamp from beside the bed in the guest room to the reading corner in the lounge"
  tasks:
    - "bringing take s | theme=the lamp | source=from beside the bed in the guest room | goal=to the reading corner in the lounge"
- id: hg-0235
  text: "find the spare key its in a little tin on the shelf above the boiler I think"
  tasks:
    - "searching find dp | theme=the spare key"
    - "check_state its c | location=in a little tin on the shelf above the boiler"
- id: hg-0236
  text: "grab the packet of crisps from behind the bread bin on the counter"
  tasks:
    - "taking grab s | theme=the packet of crisps | source=from behind the bread bin on the counter"
- id: hg-0237
  text: "put the plant by the window in the hall on the table next to the stairs"
  tasks:
    - "placing put s | theme=the plant | location=by the window in the hall | goal=on the table next to the stairs"
- id: hg-0238
  text: "close the drawer under the sink on the left"
  tasks:
    - "closing close s | theme=the drawer | location=under the sink on the left"
- id: hg-0239
  text: "bring the bowl thats on the floor near the back door to the sink"
  tasks:
    - "bringing bring s | theme=the bowl | location=on the floor near the back door | goal=to the sink"
- id: hg-0240
  text: "search the shelf above the washing machine and the basket beside it for my blue sock"
  tasks:
    - "searching search s | location=the shelf above the washing machine and the basket beside it | theme=my blue sock"
- id: hg-0241
  text: "robot hey hang on come here a sec"
  tasks:
    - "motion come s | goal=here"
  note: "'hang on' asks to wait, no task"
- id: hg-0242
  text: "ok um now can you shut the um the shed door"
  tasks:
    - "closing shut s | theme=the shed door"
- id: hg-0243
  text: "bring me like three pegs from the peg bag on the line"
  tasks:
    - "bringing bring s | beneficiary=me | theme=three pegs | source=from the peg bag on the line"
- id: hg-0244
  text: "go to the garage get the drill out the box on the bottom shelf bring it to the hallway"
  tasks:
    - "motion go s | goal=to the garage"
    - "taking get s | theme=the drill | source=out the box on the bottom shelf"
    - "bringing bring s | theme=it->the drill | goal=to the hallway"
- id: hg-0245
  text: "switch the oven and the hob off oh and open the window the kitchen is full of smoke"
  tasks:
    - "switching switch s | theme=the oven and the hob | state=off"
    - "opening open s | theme=the window"
- id: hg-0246
  text: "can you chuck me my hoodie its on the chair"
  tasks:
    - "bringing chuck s | beneficiary=me | theme=my hoodie"
  note: "a plain place remark after the request is context"
- id: hg-0247
  text: "ok robot lock up the shed and bring the key back to the hook in the kitchen"
  tasks:
    - "closing lock s | theme=the shed"
    - "bringing bring s | theme=the key | goal=to the hook in the kitchen"
- id: hg-0248
  text: "hey buddy fire up the coffee machine and set a mug down under it"
  tasks:
    - "switching fire s | state=up | theme=the coffee machine"
    - "placing set s | theme=a mug | goal=under it"
- id: hg-0249
  text: "robot can you um go and and check the oven is off in the kitchen"
  tasks:
    - "motion go s"
    - "check_state check s | theme=the oven | state=off | location=in the kitchen"
  note: "'go and check': the go is a motion task of its own"
- id: hg-0250
  text: "haul the christmas tree out of the lounge and dump it by the bins out front"
  tasks:
    - "bringing haul s | theme=the christmas tree | source=out of the lounge"
    - "placing dump s | theme=it->the christmas tree | goal=by the bins out front"
