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
    - "check_state is c | theme=it->the freezer door"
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
    - "searching find s | theme=the trowel | location=in the veg patch"
  note: "'somewhere in the veg patch' says where to look: the search's location"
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
