# Hand-written corpus I: the kinds the models miss on instructions from strangers
# (issues 13 and 16), in new wordings, rooms, objects and people, written for how
# people really talk to a home robot (lower case, no punctuation, typos, fillers,
# vocatives, run-ons):
# - verbs and phrasal verbs the corpus rarely or never showed, for every task type
#   ("nip into", "mosey over to", "ferry", "cart", "plonk", "slot", "drape", "nab",
#   "pluck", "rummage through", "scout", "comb", "flick off", "knock the lights off",
#   "boot up", "crack open", "unbolt", "pull the door to", "draw the curtains", ...);
# - verbless commands ("kettle on", "remote to the sofa", "plates in the sink"),
#   "make sure ...", questions used as requests ("is the back door locked?",
#   "where are my car keys", "can I have ...", "would you mind ...ing");
# - relative motion in new verbs and units ("edge forward", "inch back", "shuffle
#   to your left", "do a u-turn", "50 cm", "three paces");
# - the dependency kinds of issue 16: failure clauses after a plain command, "try
#   to / have a go at X, otherwise Y", "instead" / "just" / "rather", "or ... if
#   not", branch ends, restated conditions that merge across sentences, narrative
#   context with a task verb, hedges about what others did, run-on requests with
#   "and also", "because ...", "after that".
# Conventions decided here are in docs/annotation.md ("Verbless commands, 'make
# sure' and questions"). Markup: see decomplex_bt/corpus/README.md.
- id: hi-0001
  text: "pop over to the conservatory and water, no, just open the roof vent"
  tasks:
    - "motion pop s | goal=to the conservatory"
    - "opening open s | theme=the roof vent"
  note: "watering is no task type; the self-correction keeps only the open"
- id: hi-0002
  text: "nip into the utility room real quick"
  tasks:
    - "motion nip s | goal=into the utility room"
- id: hi-0003
  text: "hop over to the workbench and grab the spirit level"
  tasks:
    - "motion hop s | goal=to the workbench"
    - "taking grab s | theme=the spirit level"
- id: hi-0004
  text: "Could you wheel yourself into the dining room?"
  tasks:
    - "motion wheel s | goal=into the dining room"
- id: hi-0005
  text: "make ur way to the front porch pls"
  tasks:
    - "motion make s | goal=to the front porch"
- id: hi-0006
  text: "trundle down to the cellar and fetch a jar of pickles"
  tasks:
    - "motion trundle s | goal=to the cellar"
    - "bringing fetch s | theme=a jar of pickles"
- id: hi-0007
  text: "get yourself over to the laundry room"
  tasks:
    - "motion get s | goal=to the laundry room"
- id: hi-0008
  text: "zip over to the study and see if the printer is on"
  tasks:
    - "motion zip s | goal=to the study"
    - "check_state see s | theme=the printer | state=on"
  note: "'zip over to' is motion, not closing"
- id: hi-0009
  text: "toddle off to the nursery and check on the twins"
  tasks:
    - "motion toddle s | goal=to the nursery"
    - "check_state check s | theme=the twins"
- id: hi-0010
  text: "um run up to the loft and bring down the camping chairs"
  tasks:
    - "motion run s | goal=to the loft"
    - "bringing bring s | goal=down | theme=the camping chairs"
- id: hi-0011
  text: "hurry back to the kitchen the pasta's boiling over"
  tasks:
    - "motion hurry s | goal=to the kitchen"
  note: "the pasta remark is context"
- id: hi-0012
  text: "whizz round to the garage for me"
  tasks:
    - "motion whizz s | goal=to the garage"
- id: hi-0013
  text: "robot come through to the lounge a sec"
  tasks:
    - "motion come s | goal=to the lounge"
- id: hi-0014
  text: "head on down to the basement and flick the dehumidifier off"
  tasks:
    - "motion head s | goal=to the basement"
    - "switching flick s | theme=the dehumidifier | state=off"
- id: hi-0015
  text: "go on through to the conservatory"
  tasks:
    - "motion go s | goal=to the conservatory"
- id: hi-0016
  text: "mosey on over to the bay window"
  tasks:
    - "motion mosey s | goal=to the bay window"
- id: hi-0017
  text: "run this plate over to grandma"
  tasks:
    - "bringing run s | theme=this plate | beneficiary=to grandma"
- id: hi-0018
  text: "ferry the drinks out to the patio"
  tasks:
    - "bringing ferry s | theme=the drinks | goal=to the patio"
- id: hi-0019
  text: "cart the recycling down to the bins at the end of the drive"
  tasks:
    - "bringing cart s | theme=the recycling | goal=to the bins at the end of the drive"
- id: hi-0020
  text: "drag the beanbag over to the telly"
  tasks:
    - "bringing drag s | theme=the beanbag | goal=to the telly"
- id: hi-0021
  text: "chuck me a clean tea towel"
  tasks:
    - "bringing chuck s | beneficiary=me | theme=a clean tea towel"
- id: hi-0022
  text: "toss me the phone charger would you"
  tasks:
    - "bringing toss s | beneficiary=me | theme=the phone charger"
- id: hi-0023
  text: "bring over the fruit bowl"
  tasks:
    - "bringing bring s | theme=the fruit bowl"
- id: hi-0024
  text: "can i have the tv guide"
  tasks:
    - "bringing have s | beneficiary=i | theme=the tv guide"
  note: "'can I have X' is a bringing request (as 'I need my glasses'): the verb is the lexical unit"
- id: hi-0025
  text: "fetch us the biscuit tin off the top shelf"
  tasks:
    - "bringing fetch s | beneficiary=us | theme=the biscuit tin | source=off the top shelf"
- id: hi-0026
  text: "pass over the hot sauce mate"
  tasks:
    - "bringing pass s | theme=the hot sauce"
- id: hi-0027
  text: "shift the laundry basket to the landing"
  tasks:
    - "bringing shift s | theme=the laundry basket | goal=to the landing"
- id: hi-0028
  text: "Hand over the pinking shears, please."
  tasks:
    - "bringing Hand s | theme=the pinking shears"
- id: hi-0029
  text: "get the post to dad hes in the shed"
  tasks:
    - "bringing get s | theme=the post | beneficiary=to dad"
  note: "where dad is, said after the request, is context"
- id: hi-0030
  text: "wheel the green bin out to the kerb"
  tasks:
    - "bringing wheel s | theme=the green bin | goal=to the kerb"
- id: hi-0031
  text: "bring back my travel mug from the office"
  tasks:
    - "bringing bring s | theme=my travel mug | source=from the office"
- id: hi-0032
  text: "dig out my winter boots and bring them down to the hall"
  tasks:
    - "searching dig s | theme=my winter boots"
    - "bringing bring s | theme=them->my winter boots | goal=to the hall"
- id: hi-0033
  text: "take the tea up to grandad hes in bed"
  tasks:
    - "bringing take s | theme=the tea | beneficiary=to grandad"
- id: hi-0034
  text: "grab us a couple of ciders from the garage fridge"
  tasks:
    - "bringing grab s | beneficiary=us | theme=a couple of ciders | source=from the garage fridge"
- id: hi-0035
  text: "Could you lug the paint tins over to the back door?"
  tasks:
    - "bringing lug s | theme=the paint tins | goal=to the back door"
- id: hi-0036
  text: "send the tablet up to Priya in her room"
  tasks:
    - "bringing send s | theme=the tablet | beneficiary=to Priya | location=in her room"
- id: hi-0037
  text: "pluck the sock off the radiator"
  tasks:
    - "taking pluck s | theme=the sock | source=off the radiator"
- id: hi-0038
  text: "unhook the dog lead from the back of the door"
  tasks:
    - "taking unhook s | theme=the dog lead | source=from the back of the door"
- id: hi-0039
  text: "lift the cat off the kitchen counter shes not allowed up there"
  tasks:
    - "taking lift s | theme=the cat | source=off the kitchen counter"
- id: hi-0040
  text: "get the wet washing out of the machine"
  tasks:
    - "taking get s | theme=the wet washing | source=out of the machine"
- id: hi-0041
  text: "pull the roast out of the oven its done"
  tasks:
    - "taking pull s | theme=the roast | source=out of the oven"
- id: hi-0042
  text: "take down the fairy lights from the front window"
  tasks:
    - "taking take s | theme=the fairy lights | source=from the front window"
- id: hi-0043
  text: "clear the mugs off the coffee table"
  tasks:
    - "taking clear s | theme=the mugs | source=off the coffee table"
- id: hi-0044
  text: "collect the dirty cups from the kids rooms"
  tasks:
    - "taking collect s | theme=the dirty cups | source=from the kids rooms"
- id: hi-0045
  text: "gather up the newspapers in the porch"
  tasks:
    - "taking gather s | theme=the newspapers | location=in the porch"
- id: hi-0046
  text: "retrieve the drone from the hedge"
  tasks:
    - "taking retrieve s | theme=the drone | source=from the hedge"
- id: hi-0047
  text: "nab the last croissant from the bag before Kofi does"
  tasks:
    - "taking nab s | theme=the last croissant | source=from the bag"
- id: hi-0048
  text: "snag the charger off my desk"
  tasks:
    - "taking snag s | theme=the charger | source=off my desk"
- id: hi-0049
  text: "pick the crayons up off the floor in the playroom"
  tasks:
    - "taking pick s | theme=the crayons | source=off the floor in the playroom"
- id: hi-0050
  text: "yank the weeds bag out of the wheelbarrow"
  tasks:
    - "taking yank s | theme=the weeds bag | source=out of the wheelbarrow"
- id: hi-0051
  text: "plonk the shopping on the table"
  tasks:
    - "placing plonk s | theme=the shopping | goal=on the table"
- id: hi-0052
  text: "pop the yoghurts back in the fridge"
  tasks:
    - "placing pop s | theme=the yoghurts | goal=in the fridge"
- id: hi-0053
  text: "stick these in the freezer for later"
  tasks:
    - "placing stick s | theme=these | goal=in the freezer"
- id: hi-0054
  text: "park the hoover under the stairs"
  tasks:
    - "placing park s | theme=the hoover | goal=under the stairs"
- id: hi-0055
  text: "slot the cookbook back on the shelf by the cooker"
  tasks:
    - "placing slot s | theme=the cookbook | goal=on the shelf by the cooker"
- id: hi-0056
  text: "prop the golf umbrella up in the porch"
  tasks:
    - "placing prop s | theme=the golf umbrella | goal=in the porch"
- id: hi-0057
  text: "rest the tray on the footstool"
  tasks:
    - "placing rest s | theme=the tray | goal=on the footstool"
- id: hi-0058
  text: "pile the cushions on the armchair in the corner"
  tasks:
    - "placing pile s | theme=the cushions | goal=on the armchair in the corner"
- id: hi-0059
  text: "file these bank letters in the grey cabinet"
  tasks:
    - "placing file s | theme=these bank letters | goal=in the grey cabinet"
- id: hi-0060
  text: "put the shopping away will you"
  tasks:
    - "placing put s | theme=the shopping"
- id: hi-0061
  text: "stow the suitcases up in the loft"
  tasks:
    - "placing stow s | theme=the suitcases | goal=in the loft"
- id: hi-0062
  text: "tuck the throw into the basket by the sofa"
  tasks:
    - "placing tuck s | theme=the throw | goal=into the basket by the sofa"
- id: hi-0063
  text: "hang the car keys up on the hook"
  tasks:
    - "placing hang s | theme=the car keys | goal=on the hook"
- id: hi-0064
  text: "drape the wet towel over the radiator"
  tasks:
    - "placing drape s | theme=the wet towel | goal=over the radiator"
- id: hi-0065
  text: "shove the wellies in the cupboard under the stairs"
  tasks:
    - "placing shove s | theme=the wellies | goal=in the cupboard under the stairs"
- id: hi-0066
  text: "dump the sand toys in the blue bucket"
  tasks:
    - "placing dump s | theme=the sand toys | goal=in the blue bucket"
- id: hi-0067
  text: "bin these old batteries"
  tasks:
    - "placing bin s | theme=these old batteries"
  note: "'bin X' puts X in the bin: placing without a goal"
- id: hi-0068
  text: "set the wine glasses out on the dining table"
  tasks:
    - "placing set s | theme=the wine glasses | goal=on the dining table"
- id: hi-0069
  text: "stack the clean plates in the cupboard above the sink"
  tasks:
    - "placing stack s | theme=the clean plates | goal=in the cupboard above the sink"
- id: hi-0070
  text: "stand the ironing board against the wall in the utility room"
  tasks:
    - "placing stand s | theme=the ironing board | goal=against the wall in the utility room"
- id: hi-0071
  text: "rummage through the kitchen drawers for the spare key"
  tasks:
    - "searching rummage s | location=through the kitchen drawers | theme=the spare key"
- id: hi-0072
  text: "track down the instruction manual for the blender"
  tasks:
    - "searching track s | theme=the instruction manual for the blender"
- id: hi-0073
  text: "poke around the shed for the hedge shears"
  tasks:
    - "searching poke s | location=around the shed | theme=the hedge shears"
- id: hi-0074
  text: "have a look for my reading glasses theyve gone walkabout"
  tasks:
    - "searching look s | theme=my reading glasses"
  note: "'have a look for': look is the lexical unit"
- id: hi-0075
  text: "scout the garden for the frisbee"
  tasks:
    - "searching scout s | location=the garden | theme=the frisbee"
- id: hi-0076
  text: "scan the living room for my earbuds"
  tasks:
    - "searching scan s | location=the living room | theme=my earbuds"
- id: hi-0077
  text: "see if you can find the sellotape"
  tasks:
    - "searching find s | theme=the sellotape"
  note: "'see if you can X' is an attempt framing X, not a check of its own"
- id: hi-0078
  text: "comb the attic for the christmas decorations"
  tasks:
    - "searching comb s | location=the attic | theme=the christmas decorations"
- id: hi-0079
  text: "find me the masking tape"
  tasks:
    - "searching find s | beneficiary=me | theme=the masking tape"
- id: hi-0080
  text: "root around in the toy box for the blue crayon"
  tasks:
    - "searching root s | location=in the toy box | theme=the blue crayon"
- id: hi-0081
  text: "look around the garage for the bike pump"
  tasks:
    - "searching look s | location=around the garage | theme=the bike pump"
- id: hi-0082
  text: "peek under the beds for my slippers"
  tasks:
    - "searching peek s | location=under the beds | theme=my slippers"
- id: hi-0083
  text: "check the coat pockets in the hall for my bus pass"
  tasks:
    - "searching check s | location=the coat pockets in the hall | theme=my bus pass"
- id: hi-0084
  text: "make sure the kids are asleep"
  tasks:
    - "check_state make s | theme=the kids | state=asleep"
  note: "'make sure' of a state the robot cannot bring about is a check: make is the lexical unit"
- id: hi-0085
  text: "double check the gas hob is off"
  tasks:
    - "check_state check s | theme=the gas hob | state=off"
- id: hi-0086
  text: "find out whether the dryer is done"
  tasks:
    - "check_state find s | theme=the dryer | state=done"
- id: hi-0087
  text: "have a look whether the garage door is shut"
  tasks:
    - "check_state look s | theme=the garage door | state=shut"
- id: hi-0088
  text: "can you tell me if the bath is full yet"
  tasks:
    - "check_state tell s | theme=the bath | state=full"
- id: hi-0089
  text: "confirm the oven's off before we leave"
  tasks:
    - "check_state confirm s | theme=the oven | state=off"
- id: hi-0090
  text: "inspect the hall smoke alarm its been beeping"
  tasks:
    - "check_state inspect s | theme=the hall smoke alarm"
- id: hi-0091
  text: "go and check the back gate is bolted"
  tasks:
    - "motion go s"
    - "check_state check s | theme=the back gate | state=bolted"
- id: hi-0092
  text: "flip on the extractor fan"
  tasks:
    - "switching flip s | state=on | theme=the extractor fan"
- id: hi-0093
  text: "kill the music in the kitchen"
  tasks:
    - "switching kill s | theme=the music | location=in the kitchen"
- id: hi-0094
  text: "crank up the radiator in the nursery"
  tasks:
    - "switching crank s | state=up | theme=the radiator | location=in the nursery"
- id: hi-0095
  text: "shut off the water heater"
  tasks:
    - "switching shut s | state=off | theme=the water heater"
- id: hi-0096
  text: "knock the lights off in the hallway"
  tasks:
    - "switching knock s | theme=the lights | state=off | location=in the hallway"
- id: hi-0097
  text: "get the heating going its freezing"
  tasks:
    - "switching get s | theme=the heating | state=going"
- id: hi-0098
  text: "stick the kettle on for a brew"
  tasks:
    - "switching stick s | theme=the kettle | state=on"
- id: hi-0099
  text: "whack the heating on in the bathroom"
  tasks:
    - "switching whack s | theme=the heating | state=on | location=in the bathroom"
- id: hi-0100
  text: "boot up the desktop in the study"
  tasks:
    - "switching boot s | state=up | theme=the desktop | location=in the study"
- id: hi-0101
  text: "power off the monitor"
  tasks:
    - "switching power s | state=off | theme=the monitor"
- id: hi-0102
  text: "dim the lights in the dining room"
  tasks:
    - "switching dim s | theme=the lights | location=in the dining room"
- id: hi-0103
  text: "turn the telly down a bit"
  tasks:
    - "switching turn s | theme=the telly | state=down"
- id: hi-0104
  text: "hit the lights"
  tasks:
    - "switching hit s | theme=the lights"
- id: hi-0105
  text: "put the big light on in here"
  tasks:
    - "switching put s | theme=the big light | state=on | location=in here"
- id: hi-0106
  text: "run the dishwasher tonight"
  tasks:
    - "switching run s | theme=the dishwasher"
- id: hi-0107
  text: "start up the tumble dryer"
  tasks:
    - "switching start s | state=up | theme=the tumble dryer"
- id: hi-0108
  text: "unplug the iron in the spare room"
  tasks:
    - "switching unplug s | theme=the iron | location=in the spare room"
- id: hi-0109
  text: "turn off the tap in the downstairs loo"
  tasks:
    - "switching turn s | state=off | theme=the tap | location=in the downstairs loo"
- id: hi-0110
  text: "crack the bedroom window open"
  tasks:
    - "opening crack s | theme=the bedroom window"
- id: hi-0111
  text: "throw open the curtains"
  tasks:
    - "opening throw s | theme=the curtains"
- id: hi-0112
  text: "pull open the cutlery drawer"
  tasks:
    - "opening pull s | theme=the cutlery drawer"
- id: hi-0113
  text: "pop open the boot of the car"
  tasks:
    - "opening pop s | theme=the boot of the car"
- id: hi-0114
  text: "unbolt the side gate"
  tasks:
    - "opening unbolt s | theme=the side gate"
- id: hi-0115
  text: "unlatch the garden gate for the postman"
  tasks:
    - "opening unlatch s | theme=the garden gate | beneficiary=for the postman"
- id: hi-0116
  text: "unzip the tent in the garden"
  tasks:
    - "opening unzip s | theme=the tent | location=in the garden"
- id: hi-0117
  text: "open up the shed"
  tasks:
    - "opening open s | theme=the shed"
- id: hi-0118
  text: "unscrew the lid of the jam jar"
  tasks:
    - "opening unscrew s | theme=the lid of the jam jar"
- id: hi-0119
  text: "roll up the garage shutter"
  tasks:
    - "opening roll s | theme=the garage shutter"
- id: hi-0120
  text: "raise the blinds in the study"
  tasks:
    - "opening raise s | theme=the blinds | location=in the study"
- id: hi-0121
  text: "pull the bathroom door to"
  tasks:
    - "closing pull s | theme=the bathroom door"
  note: "'pull the door to' closes it"
- id: hi-0122
  text: "push the drawer shut"
  tasks:
    - "closing push s | theme=the drawer"
- id: hi-0123
  text: "bolt the back door"
  tasks:
    - "closing bolt s | theme=the back door"
- id: hi-0124
  text: "latch the gate behind you"
  tasks:
    - "closing latch s | theme=the gate"
- id: hi-0125
  text: "zip up the sleeping bag"
  tasks:
    - "closing zip s | theme=the sleeping bag"
- id: hi-0126
  text: "seal the biscuit tin properly"
  tasks:
    - "closing seal s | theme=the biscuit tin"
- id: hi-0127
  text: "lower the blinds in the conservatory"
  tasks:
    - "closing lower s | theme=the blinds | location=in the conservatory"
- id: hi-0128
  text: "snap the lunchbox shut"
  tasks:
    - "closing snap s | theme=the lunchbox"
- id: hi-0129
  text: "lock up the shed when youre done"
  tasks:
    - "closing lock s | theme=the shed"
- id: hi-0130
  text: "draw the curtains in the nursery"
  tasks:
    - "closing draw s | theme=the curtains | location=in the nursery"
  note: "'draw the curtains' closes them"
- id: hi-0131
  text: "slam the car door would you its not shut properly"
  tasks:
    - "closing slam s | theme=the car door"
- id: hi-0132
  text: "cover the pot on the stove"
  tasks:
    - "closing cover s | theme=the pot | location=on the stove"
- id: hi-0133
  text: "kettle on"
  tasks:
    - "switching on s | theme=kettle | state=on"
  note: "verbless command: the state word is the lexical unit and the state argument"
- id: hi-0134
  text: "lights off in the hall"
  tasks:
    - "switching off s | theme=lights | state=off | location=in the hall"
- id: hi-0135
  text: "robot telly off in the den please"
  tasks:
    - "switching off s | theme=telly | state=off | location=in the den"
- id: hi-0136
  text: "heating up a notch"
  tasks:
    - "switching up s | theme=heating | state=up"
- id: hi-0137
  text: "fan on in the bedroom its roasting"
  tasks:
    - "switching on s | theme=fan | state=on | location=in the bedroom"
- id: hi-0138
  text: "Radio off now, please."
  tasks:
    - "switching off s | theme=Radio | state=off"
- id: hi-0139
  text: "porch light on for when Femi gets back"
  tasks:
    - "switching on s | theme=porch light | state=on"
  note: "'for when Femi gets back' only says when"
- id: hi-0140
  text: "hey robot the big light on please"
  tasks:
    - "switching on s | theme=the big light | state=on"
- id: hi-0141
  text: "dishwasher on if its full"
  tasks:
    - "switching on dp | theme=dishwasher | state=on"
    - "check_state its c | state=full"
- id: hi-0142
  text: "all the lights off in the lounge"
  tasks:
    - "switching off s | theme=all the lights | state=off | location=in the lounge"
- id: hi-0143
  text: "telly on, channel four"
  tasks:
    - "switching on s | theme=telly | state=on"
- id: hi-0144
  text: "garage door open please"
  tasks:
    - "opening open s | theme=garage door"
  note: "verbless: the state word is the lexical unit; opening has no state argument"
- id: hi-0145
  text: "back door shut now please"
  tasks:
    - "closing shut s | theme=back door"
- id: hi-0146
  text: "curtains closed in the lounge"
  tasks:
    - "closing closed s | theme=curtains | location=in the lounge"
- id: hi-0147
  text: "window open a crack in the bathroom"
  tasks:
    - "opening open s | theme=window | location=in the bathroom"
- id: hi-0148
  text: "front gate locked tonight please"
  tasks:
    - "closing locked s | theme=front gate"
- id: hi-0149
  text: "remote to the sofa"
  tasks:
    - "bringing to s | theme=remote | goal=to the sofa"
  note: "verbless command: the preposition of the where-to is the lexical unit"
- id: hi-0150
  text: "plates in the sink please"
  tasks:
    - "placing in s | theme=plates | goal=in the sink"
- id: hi-0151
  text: "coat on the hook"
  tasks:
    - "placing on s | theme=coat | goal=on the hook"
- id: hi-0152
  text: "a cup of tea to grandma please"
  tasks:
    - "bringing to s | theme=a cup of tea | beneficiary=to grandma"
- id: hi-0153
  text: "wet towels into the washer"
  tasks:
    - "placing into s | theme=wet towels | goal=into the washer"
- id: hi-0154
  text: "shoes off the stairs please"
  tasks:
    - "taking off s | theme=shoes | source=off the stairs"
- id: hi-0155
  text: "the post to my desk"
  tasks:
    - "bringing to s | theme=the post | goal=to my desk"
- id: hi-0156
  text: "groceries into the fridge and the bread in the bread bin"
  tasks:
    - "placing into s | theme=groceries | goal=into the fridge"
    - "placing in s | theme=the bread | goal=in the bread bin"
- id: hi-0157
  text: "kids toys back in the box"
  tasks:
    - "placing in s | theme=kids toys | goal=in the box"
- id: hi-0158
  text: "to the kitchen please"
  tasks:
    - "motion to s | goal=to the kitchen"
- id: hi-0159
  text: "back to your charger robot"
  tasks:
    - "motion back s | goal=to your charger"
  note: "'back to X' is a motion word before the where-to: it is the lexical unit"
- id: hi-0160
  text: "kettle on and two mugs out of the cupboard"
  tasks:
    - "switching on s | theme=kettle | state=on"
    - "taking out s | theme=two mugs | source=out of the cupboard"
- id: hi-0161
  text: "go to the garage. lights on in there"
  tasks:
    - "motion go s | goal=to the garage"
    - "switching on s | theme=lights | state=on | location=in there->to the garage"
- id: hi-0162
  text: "laptop to the study and charger to the bedroom"
  tasks:
    - "bringing to s | theme=laptop | goal=to the study"
    - "bringing to s | theme=charger | goal=to the bedroom"
- id: hi-0163
  text: "make sure the garage side door is locked"
  tasks:
    - "closing locked s | theme=the garage side door"
  note: "'make sure' of a state the robot can set asks it to set it: the state word is the lexical unit of that task"
- id: hi-0164
  text: "make sure the oven's off before you go to bed"
  tasks:
    - "switching off s | theme=the oven | state=off"
- id: hi-0165
  text: "make sure all the windows upstairs are shut"
  tasks:
    - "closing shut s | theme=all the windows upstairs"
- id: hi-0166
  text: "can you make sure the fridge is closed properly"
  tasks:
    - "closing closed s | theme=the fridge"
- id: hi-0167
  text: "make sure the porch light is on when it gets dark"
  tasks:
    - "switching on dp | theme=the porch light | state=on"
    - "check_state gets c | theme=it | state=dark"
- id: hi-0168
  text: "make sure you switch the iron off"
  tasks:
    - "switching switch s | theme=the iron | state=off"
  note: "'make sure you X' is a frame: the task is X"
- id: hi-0169
  text: "make sure the cat is indoors"
  tasks:
    - "check_state make s | theme=the cat | state=indoors"
- id: hi-0170
  text: "ensure the heating is off in the office"
  tasks:
    - "switching off s | theme=the heating | state=off | location=in the office"
- id: hi-0171
  text: "make sure there is milk in the fridge"
  tasks:
    - "check_state make s | theme=milk | location=in the fridge"
- id: hi-0172
  text: "robot is the conservatory door locked or not"
  tasks:
    - "check_state is s | theme=the conservatory door | state=locked"
  note: "a yes/no question about a state with nothing depending on it: a sequential check"
- id: hi-0173
  text: "robot are the attic windows closed"
  tasks:
    - "check_state are s | theme=the attic windows | state=closed"
- id: hi-0174
  text: "hey did the kids leave the garden tap running"
  tasks:
    - "check_state leave s | theme=the garden tap | state=running"
  note: "a yes/no question about what someone did tests the state it left: the predicate verb is the lexical unit"
- id: hi-0175
  text: "is there any bread left"
  tasks:
    - "check_state is s | theme=any bread"
- id: hi-0176
  text: "do we have any AA batteries"
  tasks:
    - "check_state have s | theme=any AA batteries"
- id: hi-0177
  text: "is the washing dry yet"
  tasks:
    - "check_state is s | theme=the washing | state=dry"
- id: hi-0178
  text: "where are my car keys"
  tasks:
    - "searching where s | theme=my car keys"
  note: "a where-question with no request after it asks the robot to find the thing: 'where' is the lexical unit"
- id: hi-0179
  text: "where did i put my sunglasses"
  tasks:
    - "searching where s | theme=my sunglasses"
- id: hi-0180
  text: "any idea where the tv remote is"
  tasks:
    - "searching where s | theme=the tv remote"
- id: hi-0181
  text: "have you seen my blue scarf anywhere"
  tasks:
    - "searching seen s | theme=my blue scarf"
- id: hi-0182
  text: "where's the cat got to"
  tasks:
    - "searching where s | theme=the cat"
- id: hi-0183
  text: "um where did grandma leave her hearing aid can you look for it"
  tasks:
    - "searching look s | theme=it"
  note: "a where-question answered by the request after it is no task; 'it' names the question's object, which is no argument"
- id: hi-0184
  text: "where's the sticky tape? find it and put it in the craft drawer"
  tasks:
    - "searching find s | theme=it"
    - "placing put s | theme=it | goal=in the craft drawer"
- id: hi-0185
  text: "can you pop the oven on for me"
  tasks:
    - "switching pop s | theme=the oven | state=on | beneficiary=for me"
- id: hi-0186
  text: "would you mind closing the loft hatch"
  tasks:
    - "closing closing s | theme=the loft hatch"
- id: hi-0187
  text: "do you think you could grab me the laundry off the line"
  tasks:
    - "bringing grab s | beneficiary=me | theme=the laundry | source=off the line"
- id: hi-0188
  text: "any chance you could find my other earring"
  tasks:
    - "searching find s | theme=my other earring"
- id: hi-0189
  text: "could you be a star and switch the hallway light on"
  tasks:
    - "switching switch s | theme=the hallway light | state=on"
- id: hi-0190
  text: "is the curling iron still plugged in? unplug it if it is"
  tasks:
    - "check_state is c | theme=the curling iron | state=plugged"
    - "switching unplug dp | theme=it->the curling iron"
    - "check_state is c | theme=it->the curling iron"
- id: hi-0191
  text: "is the hen house shut? if not shut it"
  tasks:
    - "check_state is c | theme=the hen house | state=shut"
    - "closing shut@2 dn | theme=it->the hen house"
- id: hi-0192
  text: "where's the dog's ball"
  tasks:
    - "searching where s | theme=the dog's ball"
- id: hi-0193
  text: "is anyone in the bathroom"
  tasks:
    - "check_state is s | theme=anyone | location=in the bathroom"
- id: hi-0194
  text: "where have the twins hidden the tv remote"
  tasks:
    - "searching where s | theme=the tv remote"
- id: hi-0195
  text: "wheres my wallet gone can you hunt for it"
  tasks:
    - "searching hunt s | theme=it"
- id: hi-0196
  text: "do you know where my passport is"
  tasks:
    - "searching where s | theme=my passport"
- id: hi-0197
  text: "could you check whether the chickens have water"
  tasks:
    - "check_state check s | theme=the chickens"
- id: hi-0198
  text: "is the baby monitor switched on in the nursery"
  tasks:
    - "check_state is s | theme=the baby monitor | state=on | location=in the nursery"
- id: hi-0199
  text: "edge forward a tiny bit"
  tasks:
    - "motion edge s | direction=forward | distance=a tiny bit"
- id: hi-0200
  text: "inch back a little"
  tasks:
    - "motion inch s | direction=back | distance=a little"
- id: hi-0201
  text: "shuffle to your left"
  tasks:
    - "motion shuffle s | direction=to your left"
- id: hi-0202
  text: "nudge forward like half a metre"
  tasks:
    - "motion nudge s | direction=forward | distance=half a metre"
- id: hi-0203
  text: "back off a bit robot"
  tasks:
    - "motion back s | distance=a bit"
- id: hi-0204
  text: "reverse two metres"
  tasks:
    - "motion reverse s | distance=two metres"
- id: hi-0205
  text: "go back three steps"
  tasks:
    - "motion go s | direction=back | distance=three steps"
- id: hi-0206
  text: "turn round"
  tasks:
    - "motion turn s | direction=round"
- id: hi-0207
  text: "do a u-turn"
  tasks:
    - "motion do s | angle=a u-turn"
- id: hi-0208
  text: "rotate ninety degrees to the left"
  tasks:
    - "motion rotate s | angle=ninety degrees | direction=to the left"
- id: hi-0209
  text: "swivel round please"
  tasks:
    - "motion swivel s | direction=round"
- id: hi-0210
  text: "move forwards 50 cm"
  tasks:
    - "motion move s | direction=forwards | distance=50 cm"
- id: hi-0211
  text: "roll ahead about a metre"
  tasks:
    - "motion roll s | direction=ahead | distance=a metre"
- id: hi-0212
  text: "step to the right a couple of paces"
  tasks:
    - "motion step s | direction=to the right | distance=a couple of paces"
- id: hi-0213
  text: "uh turn left a bit"
  tasks:
    - "motion turn s | direction=left | angle=a bit"
- id: hi-0214
  text: "continue straight ahead"
  tasks:
    - "motion continue s | direction=straight ahead"
- id: hi-0215
  text: "drive forward one foot"
  tasks:
    - "motion drive s | direction=forward | distance=one foot"
- id: hi-0216
  text: "come forward a step"
  tasks:
    - "motion come s | direction=forward | distance=a step"
- id: hi-0217
  text: "turn right then go forward a metre"
  tasks:
    - "motion turn s | direction=right"
    - "motion go s | direction=forward | distance=a metre"
- id: hi-0218
  text: "spin 180"
  tasks:
    - "motion spin s | angle=180"
- id: hi-0219
  text: "pivot left a quarter turn"
  tasks:
    - "motion pivot s | direction=left | angle=a quarter turn"
- id: hi-0220
  text: "move back a smidge"
  tasks:
    - "motion move s | direction=back | distance=a smidge"
- id: hi-0221
  text: "back up 2 feet"
  tasks:
    - "motion back s | distance=2 feet"
- id: hi-0222
  text: "tunr aroud"
  tasks:
    - "motion tunr s | direction=aroud"
- id: hi-0223
  text: "hey robot scooch over to the left a bit"
  tasks:
    - "motion scooch s | direction=to the left | distance=a bit"
- id: hi-0224
  text: "face the other way and back up a touch"
  tasks:
    - "motion face s | direction=the other way"
    - "motion back s | distance=a touch"
- id: hi-0225
  text: "move left 30 centimetres"
  tasks:
    - "motion move s | direction=left | distance=30 centimetres"
- id: hi-0226
  text: "go forward a bit and pick up the sock in front of you"
  tasks:
    - "motion go s | direction=forward | distance=a bit"
    - "taking pick s | theme=the sock | location=in front of you"
- id: hi-0227
  text: "back up a metre and open the fridge door"
  tasks:
    - "motion back s | distance=a metre"
    - "opening open s | theme=the fridge door"
- id: hi-0228
  text: "spin round and come over here"
  tasks:
    - "motion spin s | direction=round"
    - "motion come s | goal=here"
- id: hi-0229
  text: "rotate a full circle"
  tasks:
    - "motion rotate s | angle=a full circle"
- id: hi-0230
  text: "um go forward like two steps"
  tasks:
    - "motion go s | direction=forward | distance=two steps"
- id: hi-0231
  text: "shift right half a metre so i can get past"
  tasks:
    - "motion shift s | direction=right | distance=half a metre"
- id: hi-0232
  text: "if the hoover is in your path, back off a little"
  tasks:
    - "check_state is c | theme=the hoover | location=in your path"
    - "motion back dp | distance=a little"
- id: hi-0233
  text: "spin around nice and slowly"
  tasks:
    - "motion spin s | direction=around | manner=slowly"
- id: hi-0234
  text: "turn 45 degrees right and move forward 1 metre"
  tasks:
    - "motion turn s | angle=45 degrees | direction=right"
    - "motion move s | direction=forward | distance=1 metre"
- id: hi-0235
  text: "head left"
  tasks:
    - "motion head s | direction=left"
- id: hi-0236
  text: "walk backwards three paces"
  tasks:
    - "motion walk s | direction=backwards | distance=three paces"
- id: hi-0237
  text: "turn to your right a little bit"
  tasks:
    - "motion turn s | direction=to your right | angle=a little bit"
- id: hi-0238
  text: "head straight ahead for about 3 metres"
  tasks:
    - "motion head s | direction=straight ahead | distance=3 metres"
- id: hi-0239
  text: "turn around, the kitchen is behind you"
  tasks:
    - "motion turn s | direction=around"
  note: "where the kitchen is, is context"
- id: hi-0240
  text: "move a little to the left and put the plant on the stool"
  tasks:
    - "motion move s | distance=a little | direction=to the left"
    - "placing put s | theme=the plant | goal=on the stool"
- id: hi-0241
  text: "creep forward slowly"
  tasks:
    - "motion creep s | direction=forward | manner=slowly"
- id: hi-0242
  text: "robot reverse a bit youre blocking the door"
  tasks:
    - "motion reverse s | distance=a bit"
- id: hi-0243
  text: "spin round and switch the lamp behind you off"
  tasks:
    - "motion spin s | direction=round"
    - "switching switch s | theme=the lamp behind you | state=off"
- id: hi-0244
  text: "go forward till you reach the rug then turn right"
  tasks:
    - "motion go s | direction=forward"
    - "motion turn s | direction=right"
  note: "'till you reach the rug' only says how far: no task"
- id: hi-0245
  text: "fire up the pressure washer. if it won't go, fetch me the spare spark plug from the shed"
  tasks:
    - "switching fire c | state=up | theme=the pressure washer"
    - "bringing fetch dn | beneficiary=me | theme=the spare spark plug | source=from the shed"
  note: "implicit negative: the bare failure clause makes the plain command the condition"
- id: hi-0246
  text: "robot open the velux in the loft if that doesnt work put the fan on up there"
  tasks:
    - "opening open c | theme=the velux | location=in the loft"
    - "switching put dn | theme=the fan | state=on | location=up there->in the loft"
- id: hi-0247
  text: "Unplug the freezer in the garage. If the plug won't come out, switch it off at the wall."
  tasks:
    - "switching Unplug c | theme=the freezer | location=in the garage"
    - "switching switch dn | theme=it->the freezer | state=off"
  note: "'if the plug won't come out' is the unplugging's own failure: no task of its own"
- id: hi-0248
  text: "lock the car. if the key fob doesnt work come back and tell me"
  tasks:
    - "closing lock c | theme=the car"
    - "motion come dn"
  note: "telling is no task type"
- id: hi-0249
  text: "turn the dehumidifier on in the cellar. if nothing happens fetch the extension lead from under the stairs"
  tasks:
    - "switching turn c | theme=the dehumidifier | state=on | location=in the cellar"
    - "bringing fetch dn | theme=the extension lead | source=from under the stairs"
- id: hi-0250
  text: "reboot the wifi box in the hall if it doesnt come back up bring me the laptop"
  tasks:
    - "switching reboot c | theme=the wifi box | location=in the hall"
    - "bringing bring dn | beneficiary=me | theme=the laptop"
  note: "'come back up' in the failure clause is no motion"
- id: hi-0251
  text: "get the step stool out of the pantry. if you cant reach it, just bring me the grabber"
  tasks:
    - "taking get c | theme=the step stool | source=out of the pantry"
    - "bringing bring dn | beneficiary=me | theme=the grabber"
- id: hi-0252
  text: "hey buddy start the robot mower and if it wont go come find me in the office"
  tasks:
    - "switching start c | theme=the robot mower"
    - "motion come dn"
    - "searching find dn | theme=me | location=in the office"
- id: hi-0253
  text: "Close the skylight in the bathroom. If it won't shut all the way, pull the blind down."
  tasks:
    - "closing Close c | theme=the skylight | location=in the bathroom"
    - "closing pull dn | theme=the blind"
- id: hi-0254
  text: "switch the tumble dryer on. no joy? then hang the sheets on the airer"
  tasks:
    - "switching switch c | theme=the tumble dryer | state=on"
    - "placing hang dn | theme=the sheets | goal=on the airer"
  note: "'no joy?' is a bare failure question"
- id: hi-0255
  text: "pop the heating on. if the boiler wont light, bring the fan heater up from the garage"
  tasks:
    - "switching pop c | theme=the heating | state=on"
    - "bringing bring dn | theme=the fan heater | goal=up | source=from the garage"
- id: hi-0256
  text: "prise open the paint tin on the workbench, if you cant get it open hand it to Jonas"
  tasks:
    - "opening prise c | theme=the paint tin | location=on the workbench"
    - "bringing hand dn | theme=it->the paint tin | beneficiary=to Jonas"
- id: hi-0257
  text: "Unlock my bike. If the code doesn't work, bring me the spare key from the key box."
  tasks:
    - "opening Unlock c | theme=my bike"
    - "bringing bring dn | beneficiary=me | theme=the spare key | source=from the key box"
- id: hi-0258
  text: "put the casserole in the slow cooker and if it doesnt fit leave it in the big pan on the hob"
  tasks:
    - "placing put c | theme=the casserole | goal=in the slow cooker"
    - "placing leave dn | theme=it->the casserole | goal=in the big pan on the hob"
- id: hi-0259
  text: "could you switch the hot tub on, if it wont start no worries just shut the lid"
  tasks:
    - "switching switch c | theme=the hot tub | state=on"
    - "closing shut dn | theme=the lid"
- id: hi-0260
  text: "mute the tv in the lounge if the remote doesnt work just turn it off at the set"
  tasks:
    - "switching mute c | theme=the tv | location=in the lounge"
    - "switching turn dn | theme=it->the tv | state=off"
- id: hi-0261
  text: "Turn the sprinkler off in the back garden. If it won't stop, shut the water off at the main tap."
  tasks:
    - "switching Turn c | theme=the sprinkler | state=off | location=in the back garden"
    - "switching shut dn | theme=the water | state=off"
- id: hi-0262
  text: "lift the christmas tree box down from the loft, if its too much for you just bring the baubles"
  tasks:
    - "taking lift dn | theme=the christmas tree box | source=from the loft"
    - "check_state its c | state=much"
    - "bringing bring dp | theme=the baubles"
  note: "'too much for you' is a condition of its own, and 'just' makes the lift its else-branch"
- id: hi-0263
  text: "try and fish the ring out of the plughole otherwise bring me the wrench from under the sink"
  tasks:
    - "taking fish c | theme=the ring | source=out of the plughole"
    - "bringing bring dn | beneficiary=me | theme=the wrench | source=from under the sink"
- id: hi-0264
  text: "Try to open the back gate, otherwise give the parcel to Mrs Okafor next door."
  tasks:
    - "opening open c | theme=the back gate"
    - "bringing give dn | theme=the parcel | beneficiary=to Mrs Okafor"
- id: hi-0265
  text: "can you try to switch the bathroom fan on otherwise just open the window in there"
  tasks:
    - "switching switch c | theme=the bathroom fan | state=on"
    - "opening open dn | theme=the window | location=in there"
- id: hi-0266
  text: "try getting the cake out of the tin otherwise put the whole tin in the fridge"
  tasks:
    - "taking getting c | theme=the cake | source=out of the tin"
    - "placing put dn | theme=the whole tin | goal=in the fridge"
- id: hi-0267
  text: "Try finding my car keys in the hall. If not, check my coat pocket."
  tasks:
    - "searching finding c | theme=my car keys | location=in the hall"
    - "searching check dn | location=my coat pocket"
- id: hi-0268
  text: "try to get the printer in the study working else bring the documents to the library"
  tasks:
    - "switching get c | theme=the printer | location=in the study | state=working"
    - "bringing bring dn | theme=the documents | goal=to the library"
- id: hi-0269
  text: "attempt to lift the cool box into the boot, failing that leave it by the car"
  tasks:
    - "placing lift c | theme=the cool box | goal=into the boot"
    - "placing leave dn | theme=it->the cool box | goal=by the car"
- id: hi-0270
  text: "have a go at opening the stuck drawer in the desk and if that fails fetch the screwdriver"
  tasks:
    - "opening opening c | theme=the stuck drawer | location=in the desk"
    - "bringing fetch dn | theme=the screwdriver"
  note: "'have a go at X' is an attempt, like 'try to X'"
- id: hi-0271
  text: "try to turn the radiator down in the spare room, otherwise crack the window open in there"
  tasks:
    - "switching turn c | theme=the radiator | state=down | location=in the spare room"
    - "opening crack dn | theme=the window | location=in there->in the spare room"
- id: hi-0272
  text: "try to find the cats harness otherwise just bring the carrier down from the loft"
  tasks:
    - "searching find c | theme=the cats harness"
    - "bringing bring dn | theme=the carrier | source=from the loft"
- id: hi-0273
  text: "Try to put the bike in the shed. Otherwise lean it against the back wall."
  tasks:
    - "placing put c | theme=the bike | goal=in the shed"
    - "placing lean dn | theme=it->the bike | goal=against the back wall"
- id: hi-0274
  text: "see if you can unlock the back door if not come round to the front"
  tasks:
    - "opening unlock c | theme=the back door"
    - "motion come dn | goal=to the front"
- id: hi-0275
  text: "try n switch the telly on in the kids room otherwise put the tablet on for them"
  tasks:
    - "switching switch c | theme=the telly | state=on | location=in the kids room"
    - "switching put dn | theme=the tablet | state=on | beneficiary=for them"
- id: hi-0276
  text: "Try to close the lid of the sandpit; otherwise put the tarp over it."
  tasks:
    - "closing close c | theme=the lid of the sandpit"
    - "placing put dn | theme=the tarp | goal=over it"
- id: hi-0277
  text: "pull the hose out of the shed. if its all tangled up just bring me the short one from the garage instead"
  tasks:
    - "taking pull dn | theme=the hose | source=out of the shed"
    - "check_state its c | state=tangled"
    - "bringing bring dp | beneficiary=me | theme=the short one | source=from the garage"
  note: "'instead': the first request is the else-branch of the later condition"
- id: hi-0278
  text: "hang the washing out on the line, but if it looks like rain put it on the airer in the utility room instead"
  tasks:
    - "placing hang dn | theme=the washing | goal=on the line"
    - "check_state looks c | theme=it | state=rain"
    - "placing put dp | theme=it->the washing | goal=on the airer in the utility room"
- id: hi-0279
  text: "put the chicken in the oven but if the oven is still cold put it back in the fridge instead"
  tasks:
    - "placing put dn | theme=the chicken | goal=in the oven"
    - "check_state is c | theme=the oven | state=cold"
    - "placing put dp | theme=it->the chicken | goal=in the fridge"
- id: hi-0280
  text: "Bring me the red wine from the rack. If there isn't any, just bring the white instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the red wine | source=from the rack"
    - "check_state is c | theme=any->the red wine"
    - "bringing bring dn | theme=the white"
  note: "a negated later condition: the first request is its positive branch, the replacement its negative one"
- id: hi-0281
  text: "Give the twins their tablets, but if they haven't done their homework, give them a book each instead."
  tasks:
    - "bringing Give dp | beneficiary=the twins | theme=their tablets"
    - "check_state done c | theme=their homework"
    - "bringing give dn | beneficiary=them->the twins | theme=a book each"
- id: hi-0282
  text: "Switch the big telly on for dad. If he's asleep in the chair, just put the radio on instead."
  tasks:
    - "switching Switch dn | theme=the big telly | state=on | beneficiary=for dad"
    - "check_state 's c | theme=he | state=asleep | location=in the chair"
    - "switching put dp | theme=the radio | state=on"
- id: hi-0283
  text: "carry the logs in from the log store and if they're wet just stack them in the porch instead"
  tasks:
    - "bringing carry dn | theme=the logs | goal=in | source=from the log store"
    - "check_state 're c | theme=they->the logs | state=wet"
    - "placing stack dp | theme=them->the logs | goal=in the porch"
- id: hi-0284
  text: "Take the rubbish out to the wheelie bin. Actually, if it's raining, just leave the bag by the back door."
  tasks:
    - "bringing Take dn | theme=the rubbish | goal=to the wheelie bin"
    - "check_state 's c | theme=it | state=raining"
    - "placing leave dp | theme=the bag | goal=by the back door"
- id: hi-0285
  text: "put the baby's bottle in the microwave, but if the microwave is being used, warm, no, put it in the jug of hot water instead"
  tasks:
    - "placing put dn | theme=the baby's bottle | goal=in the microwave"
    - "check_state is c | theme=the microwave | state=used"
    - "placing put dp | theme=it->the baby's bottle | goal=in the jug of hot water"
- id: hi-0286
  text: "fetch my big umbrella from the car, if it's not in there just bring me the little one from the hall"
  tasks:
    - "bringing fetch dp | theme=my big umbrella | source=from the car"
    - "check_state 's c | theme=it->my big umbrella | location=in there"
    - "bringing bring dn | beneficiary=me | theme=the little one | source=from the hall"
- id: hi-0287
  text: "take the kids' bikes round to the garage, but if the garage is full, lean them against the side wall instead"
  tasks:
    - "bringing take dn | theme=the kids' bikes | goal=to the garage"
    - "check_state is c | theme=the garage | state=full"
    - "placing lean dp | theme=them->the kids' bikes | goal=against the side wall"
- id: hi-0288
  text: "Hand grandpa his pills. If he's still asleep, just leave them on his bedside table instead."
  tasks:
    - "bringing Hand dn | beneficiary=grandpa | theme=his pills"
    - "check_state 's c | theme=he->grandpa | state=asleep"
    - "placing leave dp | theme=them->his pills | goal=on his bedside table"
- id: hi-0289
  text: "Bring me a can of coke from the fridge. If you can't find one, bring me a lemonade instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=a can of coke | source=from the fridge"
    - "searching find c | theme=one->a can of coke"
    - "bringing bring dn | beneficiary=me | theme=a lemonade"
  note: "the first bring depends on the implied search: the find is the condition"
- id: hi-0290
  text: "get me my black hoodie from the wardrobe and if you cant see it just grab me any jumper"
  tasks:
    - "bringing get dp | beneficiary=me | theme=my black hoodie | source=from the wardrobe"
    - "searching see c | theme=it->my black hoodie"
    - "bringing grab dn | beneficiary=me | theme=any jumper"
- id: hi-0291
  text: "Switch on the ceiling fan in the study. If Ines is on a video call, just open the window a bit instead."
  tasks:
    - "switching Switch dn | state=on | theme=the ceiling fan | location=in the study"
    - "check_state is c | theme=Ines | location=on a video call"
    - "opening open dp | theme=the window"
- id: hi-0292
  text: "Put the shopping bags on the kitchen table, or rather, if the table's covered in stuff, just put them on the floor."
  tasks:
    - "placing Put dn | theme=the shopping bags | goal=on the kitchen table"
    - "check_state 's c | theme=the table | state=covered"
    - "placing put dp | theme=them->the shopping bags | goal=on the floor"
- id: hi-0293
  text: "Move the deck chairs into the garage. If the garage door is locked, just stack them under the porch rather."
  tasks:
    - "bringing Move dn | theme=the deck chairs | goal=into the garage"
    - "check_state is c | theme=the garage door | state=locked"
    - "placing stack dp | theme=them->the deck chairs | goal=under the porch"
- id: hi-0294
  text: "bring nana a blanket if she's cold, or open the window for her if she isn't"
  tasks:
    - "bringing bring dp | beneficiary=nana | theme=a blanket"
    - "check_state 's c | theme=she->nana | state=cold"
    - "opening open dn | theme=the window | beneficiary=for her->nana"
    - "check_state is c | theme=she->nana"
  note: "'or ... if she isn't': the second request is the negative branch; the restatement merges"
- id: hi-0295
  text: "put the leftover curry in the freezer if there's room, or give it to the neighbours if not"
  tasks:
    - "placing put dp | theme=the leftover curry | goal=in the freezer"
    - "check_state 's c | theme=room"
    - "bringing give dn | theme=it->the leftover curry | beneficiary=to the neighbours"
  note: "bare 'if not' carries no task"
- id: hi-0296
  text: "Open the blinds in the office if the sun's gone in, or close them if it hasn't."
  tasks:
    - "opening Open dp | theme=the blinds | location=in the office"
    - "check_state gone c | theme=the sun"
    - "closing close dn | theme=them->the blinds"
    - "check_state has c | theme=it->the sun"
- id: hi-0297
  text: "hand the remote to Luca if he's awake or stick it on the arm of the sofa if he's not"
  tasks:
    - "bringing hand dp | theme=the remote | beneficiary=to Luca"
    - "check_state 's c | theme=he | state=awake"
    - "placing stick dn | theme=it->the remote | goal=on the arm of the sofa"
    - "check_state 's c | theme=he"
- id: hi-0298
  text: "turn the patio heater on if there are guests out there, or switch it off if not"
  tasks:
    - "switching turn dp | theme=the patio heater | state=on"
    - "check_state are c | theme=guests | location=out there"
    - "switching switch dn | theme=it->the patio heater | state=off"
- id: hi-0299
  text: "Bring in the bins if they've been emptied, or leave them out if not."
  tasks:
    - "bringing Bring dp | goal=in | theme=the bins"
    - "check_state emptied c | theme=they->the bins"
  note: "'leave them out' asks for no change: the negative branch is empty"
- id: hi-0300
  text: "Put the milk in the fridge if it's still sealed or chuck it in the bin if it isn't."
  tasks:
    - "placing Put dp | theme=the milk | goal=in the fridge"
    - "check_state 's c | theme=it->the milk | state=sealed"
    - "placing chuck dn | theme=it->the milk | goal=in the bin"
    - "check_state is c | theme=it->the milk"
- id: hi-0301
  text: "close the greenhouse door if it's windy or prop it open if not"
  tasks:
    - "closing close dp | theme=the greenhouse door"
    - "check_state 's c | theme=it | state=windy"
    - "opening prop dn | theme=it->the greenhouse door"
- id: hi-0302
  text: "fetch the paddling pool if the kids are in the garden or pop it back in the shed if they aren't"
  tasks:
    - "bringing fetch dp | theme=the paddling pool"
    - "check_state are c | theme=the kids | location=in the garden"
    - "placing pop dn | theme=it->the paddling pool | goal=in the shed"
    - "check_state are c | theme=they->the kids"
- id: hi-0303
  text: "Switch the fairy lights on if it's dark, or leave them for later if not."
  tasks:
    - "switching Switch dp | theme=the fairy lights | state=on"
    - "check_state 's c | theme=it | state=dark"
- id: hi-0304
  text: "lock the shed if the mower is back in it or open it up for dad if it isn't"
  tasks:
    - "closing lock dp | theme=the shed"
    - "check_state is c | theme=the mower | location=in it->the shed"
    - "opening open dn | theme=it->the shed | beneficiary=for dad"
    - "check_state is c | theme=it->the mower"
- id: hi-0305
  text: "Bring Marta her slippers if her feet are cold, or else get her a cup of tea if not."
  tasks:
    - "bringing Bring dp | beneficiary=Marta | theme=her slippers"
    - "check_state are c | theme=her feet | state=cold"
    - "bringing get dn | beneficiary=her->Marta | theme=a cup of tea"
- id: hi-0306
  text: "if the back gate's open, shut it. either way, put the bins out"
  tasks:
    - "check_state 's c | theme=the back gate | state=open"
    - "closing shut dp | theme=it->the back gate"
    - "placing put s | theme=the bins | goal=out"
  note: "'either way' ends the branch"
- id: hi-0307
  text: "look for my bike lights in the garage if you find them bring them in and whatever happens shut the garage door after"
  tasks:
    - "searching look c | theme=my bike lights | location=in the garage"
    - "searching find c | theme=them->my bike lights"
    - "bringing bring dp | theme=them->my bike lights | goal=in"
    - "closing shut s | theme=the garage door"
- id: hi-0308
  text: "If the oven's on, switch it off; if not, check the hob. In any case, open the back door to let the smoke out."
  tasks:
    - "check_state 's c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
    - "check_state check dn | theme=the hob"
    - "opening open s | theme=the back door"
- id: hi-0309
  text: "is there post on the mat? if so bring it to me, anyway then switch the hall light off"
  tasks:
    - "check_state is c | theme=post | location=on the mat"
    - "bringing bring dp | theme=it->post | beneficiary=to me"
    - "switching switch s | theme=the hall light | state=off"
- id: hi-0310
  text: "If the heating's off, put it on for an hour, otherwise leave it. Regardless, close the curtains in the lounge."
  tasks:
    - "check_state 's c | theme=the heating | state=off"
    - "switching put dp | theme=it->the heating | state=on"
    - "closing close s | theme=the curtains | location=in the lounge"
  note: "'leave it' is no task"
- id: hi-0311
  text: "try to start the car and if that doesnt work fetch the jump leads from the garage, then whatever happens lock it again"
  tasks:
    - "switching start c | theme=the car"
    - "bringing fetch dn | theme=the jump leads | source=from the garage"
    - "closing lock s | theme=it->the car"
- id: hi-0312
  text: "if the kids are in the garden bring them their juice, and no matter what shut the side gate"
  tasks:
    - "check_state are c | theme=the kids | location=in the garden"
    - "bringing bring dp | beneficiary=them->the kids | theme=their juice"
    - "closing shut s | theme=the side gate"
- id: hi-0313
  text: "Check if the chest freezer in the garage is closed. If it isn't, close it. Afterwards, bring me a tub of ice cream."
  tasks:
    - "check_state Check c | theme=the chest freezer in the garage | state=closed"
    - "check_state is@2 c | theme=it->the chest freezer in the garage"
    - "closing close dn | theme=it->the chest freezer in the garage"
    - "bringing bring s | beneficiary=me | theme=a tub of ice cream"
- id: hi-0314
  text: "if grandma's awake give her the crossword otherwise let her sleep and in either case switch the landing light off"
  tasks:
    - "check_state 's c | theme=grandma | state=awake"
    - "bringing give dp | beneficiary=her->grandma | theme=the crossword"
    - "switching switch s | theme=the landing light | state=off"
  note: "'let her sleep' is no task"
- id: hi-0315
  text: "If there's washing in the machine, hang it up. Either way, switch the machine off at the wall afterwards."
  tasks:
    - "check_state 's c | theme=washing | location=in the machine"
    - "placing hang dp | theme=it->washing"
    - "switching switch s | theme=the machine | state=off"
- id: hi-0316
  text: "if you find the dogs ball in the garden put it in his bed, if not dont worry, and then regardless lock the back door"
  tasks:
    - "searching find c | theme=the dogs ball | location=in the garden"
    - "placing put dp | theme=it->the dogs ball | goal=in his bed"
    - "closing lock s | theme=the back door"
- id: hi-0317
  text: "open the fridge and if the milk's off bin it, anyway after that close the fridge and come to the lounge"
  tasks:
    - "opening open s | theme=the fridge"
    - "check_state 's c | theme=the milk | state=off"
    - "placing bin dp | theme=it->the milk"
    - "closing close s | theme=the fridge"
    - "motion come s | goal=to the lounge"
- id: hi-0318
  text: "When the dishwasher's finished, empty it, no, put the clean glasses in the cabinet; whatever happens, switch the kitchen light off."
  tasks:
    - "check_state finished c | theme=the dishwasher"
    - "placing put dp | theme=the clean glasses | goal=in the cabinet"
    - "switching switch s | theme=the kitchen light | state=off"
- id: hi-0319
  text: "go and see if the baby's awake if she is bring her down and either way close the nursery curtains"
  tasks:
    - "motion go s"
    - "check_state see c | theme=the baby | state=awake"
    - "check_state is c | theme=she->the baby"
    - "bringing bring dp | theme=her->the baby | goal=down"
    - "closing close s | theme=the nursery curtains"
- id: hi-0320
  text: "If Olek's car is in the drive, open the garage for him, otherwise lock it, and in both cases turn the porch light on."
  tasks:
    - "check_state is c | theme=Olek's car | location=in the drive"
    - "opening open dp | theme=the garage | beneficiary=for him"
    - "closing lock dn | theme=it->the garage"
    - "switching turn s | theme=the porch light | state=on"
- id: hi-0321
  text: "if its raining bring the cushions in off the bench, regardless close the patio door after"
  tasks:
    - "check_state its c | state=raining"
    - "bringing bring dp | theme=the cushions | goal=in | source=off the bench"
    - "closing close s | theme=the patio door"
- id: hi-0322
  text: "Look in the shed for the bike pump. If you can't find it there, look in the car. Whatever happens, come back to the kitchen after."
  tasks:
    - "searching Look c | location=in the shed | theme=the bike pump"
    - "searching find c | theme=it->the bike pump | location=there->in the shed"
    - "searching look dn | location=in the car"
    - "motion come s | goal=to the kitchen"
- id: hi-0323
  text: "check if the hamster has water. if he doesn't, fill, um, no, bring me his bottle"
  tasks:
    - "check_state check c | theme=the hamster"
    - "check_state does c | theme=he->the hamster"
    - "bringing bring dn | beneficiary=me | theme=his bottle"
  note: "'if he doesn't' restates the check with the auxiliary: it merges"
- id: hi-0324
  text: "the shed padlock might be undone. if it is, lock it"
  tasks:
    - "check_state be c | theme=the shed padlock | state=undone"
    - "check_state is c | theme=it->the shed padlock"
    - "closing lock dp | theme=it->the shed padlock"
- id: hi-0325
  text: "i think the bathroom tap is dripping. if it is turn it off properly. if its not dont worry"
  tasks:
    - "check_state is c | theme=the bathroom tap | state=dripping"
    - "check_state is c | theme=it->the bathroom tap"
    - "switching turn dp | theme=it->the bathroom tap | state=off"
    - "check_state its c"
  note: "the hedge is the condition; both restatements merge; 'dont worry' is no task"
- id: hi-0326
  text: "Have a look whether the car windows are open. If they are, close them. If they aren't, lock the car."
  tasks:
    - "check_state look c | theme=the car windows | state=open"
    - "check_state are@2 c | theme=they->the car windows"
    - "closing close dp | theme=them->the car windows"
    - "check_state are c | theme=they->the car windows"
    - "closing lock dn | theme=the car"
- id: hi-0327
  text: "There could be some batteries in the kitchen drawer. If there are, put two in the tv remote. If there aren't any, bring me the remote."
  tasks:
    - "check_state be c | theme=some batteries | location=in the kitchen drawer"
    - "check_state are c"
    - "placing put dp | theme=two | goal=in the tv remote"
    - "check_state are c | theme=any->some batteries"
    - "bringing bring dn | beneficiary=me | theme=the remote"
- id: hi-0328
  text: "see whether the guinea pigs are in their hutch. if they aren't, look for them in the veg patch"
  tasks:
    - "check_state see c | theme=the guinea pigs | location=in their hutch"
    - "check_state are@2 c | theme=they->the guinea pigs"
    - "searching look dn | theme=them->the guinea pigs | location=in the veg patch"
- id: hi-0329
  text: "Maybe the parcel is at the side door. If it is, bring it in. If it isn't, check the porch."
  tasks:
    - "check_state is c | theme=the parcel | location=at the side door"
    - "check_state is c | theme=it->the parcel"
    - "bringing bring dp | theme=it->the parcel | goal=in"
    - "check_state is c | theme=it->the parcel"
    - "searching check dn | location=the porch"
- id: hi-0330
  text: "look in the fridge for the butter. if you find some bring it to the table, if you dont find any, no, just bring me the margarine"
  tasks:
    - "searching look c | location=in the fridge | theme=the butter"
    - "searching find c | theme=some->the butter"
    - "bringing bring dp | theme=it->the butter | goal=to the table"
    - "searching find c | theme=any->the butter"
    - "bringing bring dn | beneficiary=me | theme=the margarine"
  note: "both restatements merge into the look"
- id: hi-0331
  text: "Find out whether Kofi is in the garage. If he is, bring him his phone. If he isn't, put it on his desk."
  tasks:
    - "check_state Find c | theme=Kofi | location=in the garage"
    - "check_state is@2 c | theme=he->Kofi"
    - "bringing bring dp | beneficiary=him->Kofi | theme=his phone"
    - "check_state is c | theme=he->Kofi"
    - "placing put dn | theme=it->his phone | goal=on his desk"
- id: hi-0332
  text: "the hallway radiator may be off. if it is, turn it back on"
  tasks:
    - "check_state be c | theme=the hallway radiator | state=off"
    - "check_state is c | theme=it->the hallway radiator"
    - "switching turn dp | theme=it->the hallway radiator | state=on"
- id: hi-0333
  text: "I reckon there's cake left in the tin. If there is some, bring me a slice. If there isn't, bring me a biscuit."
  tasks:
    - "check_state 's c | theme=cake | location=in the tin"
    - "check_state is c | theme=some->cake"
    - "bringing bring dp | beneficiary=me | theme=a slice"
    - "check_state is c"
    - "bringing bring dn | beneficiary=me | theme=a biscuit"
- id: hi-0334
  text: "Check the washing machine's finished. If it has, hang the clothes on the airer. If it hasn't, come back later."
  tasks:
    - "check_state Check c | theme=the washing machine | state=finished"
    - "check_state has c | theme=it->the washing machine"
    - "placing hang dp | theme=the clothes | goal=on the airer"
    - "check_state has c | theme=it->the washing machine"
    - "motion come dn"
- id: hi-0335
  text: "there might be a spare toothbrush in the bathroom cabinet, if there is one give it to our guest, if there isn't one don't bother"
  tasks:
    - "check_state be c | theme=a spare toothbrush | location=in the bathroom cabinet"
    - "check_state is c | theme=one->a spare toothbrush"
    - "bringing give dp | theme=it->a spare toothbrush | beneficiary=to our guest"
    - "check_state is c | theme=one->a spare toothbrush"
  note: "'don't bother' is no task: the negative branch is empty; both restatements merge"
- id: hi-0336
  text: "Look for the spare charger in the office. If you find it, plug my phone in. If you can't find it, bring me the phone."
  tasks:
    - "searching Look c | theme=the spare charger | location=in the office"
    - "searching find c | theme=it->the spare charger"
    - "switching plug dp | theme=my phone"
    - "searching find c | theme=it->the spare charger"
    - "bringing bring dn | beneficiary=me | theme=the phone"
- id: hi-0337
  text: "the kids left the trampoline net open again, zip it up"
  tasks:
    - "closing zip s | theme=it"
  note: "narrative context: what the kids left is no task, and no condition"
- id: hi-0338
  text: "someone's put the butter back in the cupboard. put it in the fridge please"
  tasks:
    - "placing put@2 s | theme=it | goal=in the fridge"
- id: hi-0339
  text: "Dad took the ladder out and never put it back. Can you bring it back into the garage?"
  tasks:
    - "bringing bring s | theme=it | goal=into the garage"
- id: hi-0340
  text: "the cleaner switched off the fish tank pump by mistake turn it back on"
  tasks:
    - "switching turn s | theme=it | state=on"
- id: hi-0341
  text: "I opened the loft hatch to get the suitcases down. Close it for me."
  tasks:
    - "closing Close s | theme=it | beneficiary=for me"
- id: hi-0342
  text: "the wind's knocked the plant pots over on the balcony. pick them up"
  tasks:
    - "taking pick s | theme=them"
- id: hi-0343
  text: "Jonas brought his muddy boots into the lounge. Take them out to the porch."
  tasks:
    - "bringing Take s | theme=them | goal=to the porch"
- id: hi-0344
  text: "we forgot to turn the dishwasher on last night, could you start it"
  tasks:
    - "switching start s | theme=it"
- id: hi-0345
  text: "Mum left her reading glasses in the car. Fetch them for her?"
  tasks:
    - "bringing Fetch s | theme=them | beneficiary=for her"
- id: hi-0346
  text: "The builders locked the side gate when they left. Unlock it, the bin men are coming."
  tasks:
    - "opening Unlock s | theme=it"
- id: hi-0347
  text: "my son hid the tv remote somewhere in his room. find it"
  tasks:
    - "searching find s | theme=it"
- id: hi-0348
  text: "someone left the freezer door ajar overnight. shut it and check the ice cream is still frozen"
  tasks:
    - "closing shut s | theme=it"
    - "check_state check s | theme=the ice cream | state=frozen"
- id: hi-0349
  text: "I dropped a glass in the kitchen earlier. Bring me the dustpan from under the sink."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the dustpan | source=from under the sink"
- id: hi-0350
  text: "the parcel for Mr Patel got delivered to us by mistake. take it over to him please"
  tasks:
    - "bringing take s | theme=it | beneficiary=to him"
- id: hi-0351
  text: "Wren turned all the lights on upstairs and went out. Turn them off."
  tasks:
    - "switching Turn s | theme=them | state=off"
- id: hi-0352
  text: "the dog dragged the towel off the line. put it in the wash basket"
  tasks:
    - "placing put s | theme=it | goal=in the wash basket"
- id: hi-0353
  text: "I think the kids left the back gate open. If they did, close it."
  tasks:
    - "check_state left c | theme=the back gate | state=open"
    - "check_state did c"
    - "closing close dp | theme=it->the back gate"
  note: "a hedged statement about what others did is a condition: its predicate verb is the lexical unit; 'if they did' restates it and merges"
- id: hi-0354
  text: "Grandma may have left the iron on. Switch it off if she has."
  tasks:
    - "check_state left c | theme=the iron | state=on"
    - "switching Switch dp | theme=it->the iron | state=off"
    - "check_state has c"
- id: hi-0355
  text: "hey robot can you go up to the office and switch the printer on because i need to print my boarding pass and also bring me a pen from the desk and after that come back down"
  tasks:
    - "motion go s | goal=to the office"
    - "switching switch s | theme=the printer | state=on"
    - "bringing bring s | beneficiary=me | theme=a pen | source=from the desk"
    - "motion come s"
  note: "the because-clause is a reason: no task"
- id: hi-0356
  text: "so um can you check if the back door is locked and if it isn't lock it and also switch the garden lights off because its getting late and after that come and find me in the lounge"
  tasks:
    - "check_state check c | theme=the back door | state=locked"
    - "check_state is@2 c | theme=it->the back door"
    - "closing lock dn | theme=it->the back door"
    - "switching switch s | theme=the garden lights | state=off"
    - "motion come s"
    - "searching find s | theme=me | location=in the lounge"
  note: "'and also' starts another request outside the branch"
- id: hi-0357
  text: "could you take the recycling out to the green box and also bring the empty milk bottles in from the doorstep"
  tasks:
    - "bringing take s | theme=the recycling | goal=to the green box"
    - "bringing bring s | theme=the empty milk bottles | goal=in | source=from the doorstep"
- id: hi-0358
  text: "robot go to the kitchen because the oven timer's beeping and turn the oven off and take the lasagne out and put it on the hob"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "switching turn s | theme=the oven | state=off"
    - "taking take s | theme=the lasagne"
    - "placing put s | theme=it->the lasagne | goal=on the hob"
- id: hi-0359
  text: "ok so first bring me my gym bag from the car and then if my water bottle is in it bring that up too and after that lock the car"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my gym bag | source=from the car"
    - "check_state is c | theme=my water bottle | location=in it->my gym bag"
    - "bringing bring dp | theme=that->my water bottle | goal=up"
    - "closing lock s | theme=the car"
- id: hi-0360
  text: "please switch the washer on because i need my uniform for tomorrow and after that hang the towels in the bathroom and also close the bathroom window"
  tasks:
    - "switching switch s | theme=the washer | state=on"
    - "placing hang s | theme=the towels | goal=in the bathroom"
    - "closing close s | theme=the bathroom window"
  note: "'i need my uniform' inside the reason is no request"
- id: hi-0361
  text: "hey so um the baby's sleeping so could you turn the tv down and also shut the nursery door quietly and after that bring me my tea from the kitchen"
  tasks:
    - "switching turn s | theme=the tv | state=down"
    - "closing shut s | theme=the nursery door"
    - "bringing bring s | beneficiary=me | theme=my tea | source=from the kitchen"
- id: hi-0362
  text: "can you pop to the shed and get the long ladder and if the shed light is on switch it off and also bring the torch back with you because its dark out there"
  tasks:
    - "motion pop s | goal=to the shed"
    - "taking get s | theme=the long ladder"
    - "check_state is c | theme=the shed light | state=on"
    - "switching switch dp | theme=it->the shed light | state=off"
    - "bringing bring s | theme=the torch"
- id: hi-0363
  text: "i'm cold so can you close the window in the lounge and then turn the heating up and also bring me my dressing gown from the bathroom door"
  tasks:
    - "closing close s | theme=the window | location=in the lounge"
    - "switching turn s | theme=the heating | state=up"
    - "bringing bring s | beneficiary=me | theme=my dressing gown | source=from the bathroom door"
- id: hi-0364
  text: "go to the front door because someone knocked and see if there's a parcel and if there is bring it in and after that lock the door"
  tasks:
    - "motion go s | goal=to the front door"
    - "check_state see c | theme=a parcel"
    - "check_state is c"
    - "bringing bring dp | theme=it->a parcel | goal=in"
    - "closing lock s | theme=the door"
- id: hi-0365
  text: "Could you bring the laundry basket down from our room, and also, because it's nice out, hang the sheets on the line afterwards?"
  tasks:
    - "bringing bring s | theme=the laundry basket | source=from our room"
    - "placing hang s | theme=the sheets | goal=on the line"
- id: hi-0366
  text: "um can you turn off the hallway light and the the porch light and also check the cat flap is locked because the fox keeps coming in"
  tasks:
    - "switching turn s | state=off | theme=the hallway light and the the porch light"
    - "check_state check s | theme=the cat flap | state=locked"
- id: hi-0367
  text: "take the roast out of the oven and after that turn the oven off and if the gravy's bubbling turn the hob down too"
  tasks:
    - "taking take s | theme=the roast | source=out of the oven"
    - "switching turn s | theme=the oven | state=off"
    - "check_state 's c | theme=the gravy | state=bubbling"
    - "switching turn dp | theme=the hob | state=down"
- id: hi-0368
  text: "right so i was thinking can you grab me a coffee from the machine in the kitchen and also if there's any biscuits left bring a couple and after that switch the coffee machine off"
  tasks:
    - "bringing grab s | beneficiary=me | theme=a coffee | source=from the machine in the kitchen"
    - "check_state 's c | theme=any biscuits"
    - "bringing bring dp | theme=a couple"
    - "switching switch s | theme=the coffee machine | state=off"
- id: hi-0369
  text: "open the garage door because dads coming home and put the bikes to one side and also turn the garage light on"
  tasks:
    - "opening open s | theme=the garage door"
    - "placing put s | theme=the bikes | goal=to one side"
    - "switching turn s | theme=the garage light | state=on"
- id: hi-0370
  text: "switch the garden fountain on and if it doesnt do anything bring me the instructions from the kitchen drawer"
  tasks:
    - "switching switch c | theme=the garden fountain | state=on"
    - "bringing bring dn | beneficiary=me | theme=the instructions | source=from the kitchen drawer"
- id: hi-0371
  text: "Open the lid of the chest freezer. If you can't manage it, come and find me."
  tasks:
    - "opening Open c | theme=the lid of the chest freezer"
    - "motion come dn"
    - "searching find dn | theme=me"
- id: hi-0372
  text: "robot close the big gate at the end of the drive if that's no good lock the small one"
  tasks:
    - "closing close c | theme=the big gate at the end of the drive"
    - "closing lock dn | theme=the small one"
- id: hi-0373
  text: "hang the hammock up between the trees, if you cant get it to reach just leave it on the garden bench"
  tasks:
    - "placing hang c | theme=the hammock | goal=between the trees"
    - "placing leave dn | theme=it->the hammock | goal=on the garden bench"
- id: hi-0374
  text: "boot the laptop up for me and if it wont turn on plug it in"
  tasks:
    - "switching boot c | theme=the laptop | state=up | beneficiary=for me"
    - "switching plug dn | theme=it->the laptop"
  note: "'turn on' inside the failure clause is no task"
- id: hi-0375
  text: "Lock the conservatory. In case that doesn't work, pull the blinds down in there."
  tasks:
    - "closing Lock c | theme=the conservatory"
    - "closing pull dn | theme=the blinds | location=in there->the conservatory"
- id: hi-0376
  text: "get the lid off the pickle jar, no luck? give it to aunt rosa she's got strong hands"
  tasks:
    - "taking get c | theme=the lid | source=off the pickle jar"
    - "bringing give dn | theme=it | beneficiary=to aunt rosa"
- id: hi-0377
  text: "could u get the heater going in the garage if you cant bring it in here"
  tasks:
    - "switching get c | theme=the heater | state=going | location=in the garage"
    - "bringing bring dn | theme=it->the heater | goal=in here"
- id: hi-0378
  text: "close the velux in the bathroom with the pole and if you cant, just shut the bathroom door"
  tasks:
    - "closing close c | theme=the velux | location=in the bathroom"
    - "closing shut dn | theme=the bathroom door"
- id: hi-0379
  text: "unlock the bike shed. if the key won't turn, bring the bikes round to the front garden"
  tasks:
    - "opening unlock c | theme=the bike shed"
    - "bringing bring dn | theme=the bikes | goal=to the front garden"
- id: hi-0380
  text: "try to find my work badge in the car, otherwise have a look in the hall"
  tasks:
    - "searching find c | theme=my work badge | location=in the car"
    - "searching look dn | location=in the hall"
- id: hi-0381
  text: "have a go at switching the old radio on otherwise turn the smart speaker on"
  tasks:
    - "switching switching c | theme=the old radio | state=on"
    - "switching turn dn | theme=the smart speaker | state=on"
- id: hi-0382
  text: "try and get the cat off the bed if she wont move just close the bedroom door"
  tasks:
    - "taking get c | theme=the cat | source=off the bed"
    - "closing close dn | theme=the bedroom door"
- id: hi-0383
  text: "Try opening the loft hatch with the pole. If that doesn't work, bring me the tall ladder from the garage."
  tasks:
    - "opening opening c | theme=the loft hatch"
    - "bringing bring dn | beneficiary=me | theme=the tall ladder | source=from the garage"
- id: hi-0384
  text: "see if you can get the wifi box working otherwise bring my phone to the study"
  tasks:
    - "switching get c | theme=the wifi box | state=working"
    - "bringing bring dn | theme=my phone | goal=to the study"
- id: hi-0385
  text: "Try to close the shed door properly, otherwise put a brick against it."
  tasks:
    - "closing close c | theme=the shed door"
    - "placing put dn | theme=a brick | goal=against it->the shed door"
- id: hi-0386
  text: "try to grab the frisbee off the shed roof failing that come and tell me"
  tasks:
    - "taking grab c | theme=the frisbee | source=off the shed roof"
    - "motion come dn"
- id: hi-0387
  text: "put the bread in the bread bin and if the bin's full just leave it on the side instead"
  tasks:
    - "placing put dn | theme=the bread | goal=in the bread bin"
    - "check_state 's c | theme=the bin | state=full"
    - "placing leave dp | theme=it->the bread | goal=on the side"
- id: hi-0388
  text: "Bring the blow-up pool into the garden. If the grass is wet, just put it on the patio instead."
  tasks:
    - "bringing Bring dn | theme=the blow-up pool | goal=into the garden"
    - "check_state is c | theme=the grass | state=wet"
    - "placing put dp | theme=it->the blow-up pool | goal=on the patio"
- id: hi-0389
  text: "take the dog's bed up to our room but if the dog's asleep in it just leave it"
  tasks:
    - "bringing take dn | theme=the dog's bed | goal=to our room"
    - "check_state 's@2 c | theme=the dog | state=asleep | location=in it->the dog's bed"
  note: "'just leave it' is no task: the take is the else-branch, nothing happens otherwise"
- id: hi-0390
  text: "open the kitchen window for the smell but if it's pouring with rain just turn the extractor on instead"
  tasks:
    - "opening open dn | theme=the kitchen window"
    - "check_state 's c | theme=it | state=pouring"
    - "switching turn dp | theme=the extractor | state=on"
- id: hi-0391
  text: "Put the shopping in the boot. If the boot is full of junk, just put it on the back seat instead."
  tasks:
    - "placing Put dn | theme=the shopping | goal=in the boot"
    - "check_state is c | theme=the boot | state=full"
    - "placing put dp | theme=it->the shopping | goal=on the back seat"
- id: hi-0392
  text: "get me the thick duvet from the airing cupboard, if it's still damp bring me two blankets instead"
  tasks:
    - "bringing get dn | beneficiary=me | theme=the thick duvet | source=from the airing cupboard"
    - "check_state 's c | theme=it->the thick duvet | state=damp"
    - "bringing bring dp | beneficiary=me | theme=two blankets"
- id: hi-0393
  text: "Set the birthday cake on the dining table. If the kids are in there, hide it in the pantry instead."
  tasks:
    - "placing Set dn | theme=the birthday cake | goal=on the dining table"
    - "check_state are c | theme=the kids | location=in there"
    - "placing hide dp | theme=it->the birthday cake | goal=in the pantry"
- id: hi-0394
  text: "Bring me my reading glasses. If you can't see them anywhere, just bring the magnifier instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=my reading glasses"
    - "searching see c | theme=them->my reading glasses"
    - "bringing bring dn | theme=the magnifier"
- id: hi-0395
  text: "hang my suit in the wardrobe and if there's no space just hook it on the back of the door"
  tasks:
    - "placing hang dp | theme=my suit | goal=in the wardrobe"
    - "check_state 's c | theme=space"
    - "placing hook dn | theme=it->my suit | goal=on the back of the door"
  note: "a negated later condition: is there space? the hang is its positive branch, the hook its negative one"
- id: hi-0396
  text: "give the dog his dinner if he's in the kitchen or put the bowl on the floor by the back door if he isn't"
  tasks:
    - "bringing give dp | beneficiary=the dog | theme=his dinner"
    - "check_state 's c | theme=he->the dog | location=in the kitchen"
    - "placing put dn | theme=the bowl | goal=on the floor by the back door"
    - "check_state is c | theme=he->the dog"
- id: hi-0397
  text: "take the post up to Sam if he's home or leave it on the stairs if not"
  tasks:
    - "bringing take dp | theme=the post | beneficiary=to Sam"
    - "check_state 's c | theme=he | state=home"
    - "placing leave dn | theme=it->the post | goal=on the stairs"
- id: hi-0398
  text: "Open the skylight if the sun's out, or shut it if it isn't."
  tasks:
    - "opening Open dp | theme=the skylight"
    - "check_state 's c | theme=the sun | state=out"
    - "closing shut dn | theme=it->the skylight"
    - "check_state is c | theme=it->the sun"
- id: hi-0399
  text: "switch the hallway heater on if the front door is shut or close the front door if it's not"
  tasks:
    - "switching switch dp | theme=the hallway heater | state=on"
    - "check_state is c | theme=the front door | state=shut"
    - "closing close dn | theme=the front door"
    - "check_state 's c | theme=it->the front door"
- id: hi-0400
  text: "put the cheese back in the fridge if it's still wrapped or bin it if not"
  tasks:
    - "placing put dp | theme=the cheese | goal=in the fridge"
    - "check_state 's c | theme=it->the cheese | state=wrapped"
    - "placing bin dn | theme=it->the cheese"
- id: hi-0401
  text: "Pass grandma her cardigan if she's chilly, or open the window a bit if she isn't."
  tasks:
    - "bringing Pass dp | beneficiary=grandma | theme=her cardigan"
    - "check_state 's c | theme=she->grandma | state=chilly"
    - "opening open dn | theme=the window"
    - "check_state is c | theme=she->grandma"
- id: hi-0402
  text: "bring the washing basket up if the dryer's done or switch the dryer back on if it isn't"
  tasks:
    - "bringing bring dp | theme=the washing basket | goal=up"
    - "check_state 's c | theme=the dryer | state=done"
    - "switching switch dn | theme=the dryer | state=on"
    - "check_state is c | theme=it->the dryer"
- id: hi-0403
  text: "if the cat's food bowl is empty bring it over to the counter, and anyway afterwards shut the back door"
  tasks:
    - "check_state is c | theme=the cat's food bowl | state=empty"
    - "bringing bring dp | theme=it->the cat's food bowl | goal=to the counter"
    - "closing shut s | theme=the back door"
- id: hi-0404
  text: "Look for the spare remote in the drawer under the telly; if you find it, give it to Luca. Whichever way, switch the telly on."
  tasks:
    - "searching Look c | theme=the spare remote | location=in the drawer under the telly"
    - "searching find c | theme=it->the spare remote"
    - "bringing give dp | theme=it->the spare remote | beneficiary=to Luca"
    - "switching switch s | theme=the telly | state=on"
- id: hi-0405
  text: "if the blinds in the study are up put them down, no matter what switch the desk lamp on"
  tasks:
    - "check_state are c | theme=the blinds in the study | state=up"
    - "closing put dp | theme=them->the blinds in the study"
    - "switching switch s | theme=the desk lamp | state=on"
  note: "'put the blinds down' closes them"
- id: hi-0406
  text: "if there's any post bring it up, if not never mind, and after that shut the front door"
  tasks:
    - "check_state 's c | theme=any post"
    - "bringing bring dp | theme=it->any post | goal=up"
    - "closing shut s | theme=the front door"
- id: hi-0407
  text: "check the chickens have food, if they don't bring the feed bag from the shed, then regardless shut the coop"
  tasks:
    - "check_state check c | theme=the chickens"
    - "check_state do c | theme=they->the chickens"
    - "bringing bring dn | theme=the feed bag | source=from the shed"
    - "closing shut s | theme=the coop"
- id: hi-0408
  text: "If Ravi's in the garden, take him his sun hat. Otherwise put it on the hook. Either way close the back door afterwards."
  tasks:
    - "check_state 's c | theme=Ravi | location=in the garden"
    - "bringing take dp | beneficiary=him->Ravi | theme=his sun hat"
    - "placing put dn | theme=it->his sun hat | goal=on the hook"
    - "closing close s | theme=the back door"
- id: hi-0409
  text: "when the washing's done hang it out and either way put the dishwasher on"
  tasks:
    - "check_state 's c | theme=the washing | state=done"
    - "placing hang dp | theme=it->the washing | goal=out"
    - "switching put s | theme=the dishwasher | state=on"
- id: hi-0410
  text: "If there's someone at the door, open it. In any event, turn the porch light on."
  tasks:
    - "check_state 's c | theme=someone | location=at the door"
    - "opening open dp | theme=it"
    - "switching turn s | theme=the porch light | state=on"
- id: hi-0411
  text: "is the tumble dryer finished? if it is take the towels out, if not leave them, and whatever happens switch the iron on"
  tasks:
    - "check_state is c | theme=the tumble dryer | state=finished"
    - "check_state is c | theme=it->the tumble dryer"
    - "taking take dp | theme=the towels"
    - "switching switch s | theme=the iron | state=on"
- id: hi-0412
  text: "if grandad's asleep turn the telly down, anyhow bring the tea tray back to the kitchen"
  tasks:
    - "check_state 's c | theme=grandad | state=asleep"
    - "switching turn dp | theme=the telly | state=down"
    - "bringing bring s | theme=the tea tray | goal=to the kitchen"
- id: hi-0413
  text: "see if there's any bin bags under the sink. if there are some, put a new one in the kitchen bin. if there aren't, bring the roll from the garage."
  tasks:
    - "check_state see c | theme=any bin bags | location=under the sink"
    - "check_state are c | theme=some->any bin bags"
    - "placing put dp | theme=a new one | goal=in the kitchen bin"
    - "check_state are c"
    - "bringing bring dn | theme=the roll | source=from the garage"
- id: hi-0414
  text: "the side gate could be open. if it is, shut it. if it isn't, check the back gate"
  tasks:
    - "check_state be c | theme=the side gate | state=open"
    - "check_state is c | theme=it->the side gate"
    - "closing shut dp | theme=it->the side gate"
    - "check_state is c | theme=it->the side gate"
    - "check_state check dn | theme=the back gate"
- id: hi-0415
  text: "maybe the dogs lead is in the car. if it is bring it in, if its not look on the hooks in the hall"
  tasks:
    - "check_state is c | theme=the dogs lead | location=in the car"
    - "check_state is c | theme=it->the dogs lead"
    - "bringing bring dp | theme=it->the dogs lead | goal=in"
    - "check_state its c"
    - "searching look dn | location=on the hooks in the hall"
- id: hi-0416
  text: "search the toy box for the missing puzzle piece. if you find it put it in the puzzle box. if you can't find it look under the sofa"
  tasks:
    - "searching search c | location=the toy box | theme=the missing puzzle piece"
    - "searching find c | theme=it->the missing puzzle piece"
    - "placing put dp | theme=it->the missing puzzle piece | goal=in the puzzle box"
    - "searching find c | theme=it->the missing puzzle piece"
    - "searching look dn | location=under the sofa"
- id: hi-0417
  text: "Find out if the bathroom's free. If it is, run, no, just switch the shower on. If not, come back to me."
  tasks:
    - "check_state Find c | theme=the bathroom | state=free"
    - "check_state is c | theme=it->the bathroom"
    - "switching switch dp | theme=the shower | state=on"
    - "motion come dn | goal=to me"
- id: hi-0418
  text: "I think we might have some ice in the freezer. If we do, bring a few cubes to the lounge. If we don't, put the drinks in the fridge."
  tasks:
    - "check_state have c | theme=some ice | location=in the freezer"
    - "check_state do c"
    - "bringing bring dp | theme=a few cubes | goal=to the lounge"
    - "check_state do c"
    - "placing put dn | theme=the drinks | goal=in the fridge"
- id: hi-0419
  text: "check whether the printer's got paper. if it hasn't, put some in from the cupboard"
  tasks:
    - "check_state check c | theme=the printer"
    - "check_state has c | theme=it->the printer"
    - "placing put dn | theme=some | goal=in | source=from the cupboard"
- id: hi-0420
  text: "Could you check if the baby's nappy bag is packed? If it isn't, put the wipes and a spare nappy in it."
  tasks:
    - "check_state check c | theme=the baby's nappy bag | state=packed"
    - "check_state is@2 c | theme=it->the baby's nappy bag"
    - "placing put dn | theme=the wipes and a spare nappy | goal=in it->the baby's nappy bag"
- id: hi-0421
  text: "someone's moved my laptop off the desk. find it and put it back"
  tasks:
    - "searching find s | theme=it"
    - "placing put s | theme=it"
  note: "narrative context: what someone did is no task"
- id: hi-0422
  text: "The fox knocked the bin over last night. Pick the rubbish up off the drive."
  tasks:
    - "taking Pick s | theme=the rubbish | source=off the drive"
- id: hi-0423
  text: "I've spilled coffee on the sofa. Bring me a damp cloth and the stain spray."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=a damp cloth and the stain spray"
- id: hi-0424
  text: "grandma left the gas on under the soup, turn it off quick"
  tasks:
    - "switching turn s | theme=it | state=off"
- id: hi-0425
  text: "we took the garden chairs in for the winter but the table is still out there. bring it in too"
  tasks:
    - "bringing bring s | theme=it | goal=in"
- id: hi-0426
  text: "Luca has locked himself out of the bathroom. Unlock the door for him."
  tasks:
    - "opening Unlock s | theme=the door | beneficiary=for him"
- id: hi-0427
  text: "the delivery guy dropped the parcel over the fence, go and bring it in"
  tasks:
    - "motion go s"
    - "bringing bring s | theme=it | goal=in"
- id: hi-0428
  text: "Priya put her wet swimming kit in her school bag. Take it out and hang it on the line."
  tasks:
    - "taking Take s | theme=it"
    - "placing hang s | theme=it | goal=on the line"
- id: hi-0429
  text: "I just put the washing machine on but forgot the towels. Switch it off for a minute."
  tasks:
    - "switching Switch s | theme=it | state=off"
- id: hi-0430
  text: "lamp on in the study please robot"
  tasks:
    - "switching on s | theme=lamp | state=on | location=in the study"
- id: hi-0431
  text: "oven off when the timer goes"
  tasks:
    - "switching off s | theme=oven | state=off"
  note: "'when the timer goes' is an event: it only says when"
- id: hi-0432
  text: "hall light off and porch light on"
  tasks:
    - "switching off s | theme=hall light | state=off"
    - "switching on s | theme=porch light | state=on"
- id: hi-0433
  text: "heating down to eighteen"
  tasks:
    - "switching down s | theme=heating | state=down"
- id: hi-0434
  text: "dirty clothes in the basket kids"
  tasks:
    - "placing in s | theme=dirty clothes | goal=in the basket"
- id: hi-0435
  text: "umbrella to the front door for when we leave"
  tasks:
    - "bringing to s | theme=umbrella | goal=to the front door"
- id: hi-0436
  text: "the blue folder to Mr Patel in the study please"
  tasks:
    - "bringing to s | theme=the blue folder | beneficiary=to Mr Patel | location=in the study"
- id: hi-0437
  text: "where's the torch? the power's gone"
  tasks:
    - "searching where s | theme=the torch"
- id: hi-0438
  text: "where did the kids put the tv remote"
  tasks:
    - "searching where s | theme=the tv remote"
- id: hi-0439
  text: "have you seen the dog's lead"
  tasks:
    - "searching seen s | theme=the dog's lead"
- id: hi-0440
  text: "is the kettle boiled yet"
  tasks:
    - "check_state is s | theme=the kettle | state=boiled"
- id: hi-0441
  text: "are the twins still out in the garden"
  tasks:
    - "check_state are s | theme=the twins | location=in the garden"
- id: hi-0442
  text: "robot is the freezer door shut properly"
  tasks:
    - "check_state is s | theme=the freezer door | state=shut"
- id: hi-0443
  text: "make sure the tap in the garden is off"
  tasks:
    - "switching off s | theme=the tap | state=off | location=in the garden"
- id: hi-0444
  text: "make sure all the lights are off downstairs before bed"
  tasks:
    - "switching off s | theme=all the lights | state=off"
- id: hi-0445
  text: "make sure the back gate's shut would you"
  tasks:
    - "closing shut s | theme=the back gate"
- id: hi-0446
  text: "make sure the baby's asleep"
  tasks:
    - "check_state make s | theme=the baby | state=asleep"
- id: hi-0447
  text: "would you mind fetching my hot water bottle from the bedroom"
  tasks:
    - "bringing fetching s | theme=my hot water bottle | source=from the bedroom"
- id: hi-0448
  text: "could I have a glass of milk please"
  tasks:
    - "bringing have s | beneficiary=I | theme=a glass of milk"
- id: hi-0449
  text: "nip upstairs and fetch my cardigan"
  tasks:
    - "motion nip s"
    - "bringing fetch s | theme=my cardigan"
- id: hi-0450
  text: "bring in the deckchairs off the lawn"
  tasks:
    - "bringing bring s | goal=in | theme=the deckchairs | source=off the lawn"
- id: hi-0451
  text: "chuck the cushions back on the sofa"
  tasks:
    - "placing chuck s | theme=the cushions | goal=on the sofa"
- id: hi-0452
  text: "slide the laptop into its case"
  tasks:
    - "placing slide s | theme=the laptop | goal=into its case"
- id: hi-0453
  text: "scrounge up a pen for me"
  tasks:
    - "searching scrounge s | theme=a pen | beneficiary=for me"
- id: hi-0454
  text: "nose around the study for my diary"
  tasks:
    - "searching nose s | location=around the study | theme=my diary"
- id: hi-0455
  text: "grab the washing in off the line before it rains"
  tasks:
    - "bringing grab s | theme=the washing | goal=in | source=off the line"
- id: hi-0456
  text: "make tracks to the garden gate"
  tasks:
    - "motion make s | goal=to the garden gate"
- id: hi-0457
  text: "pop next door to the dining room"
  tasks:
    - "motion pop s | goal=to the dining room"
- id: hi-0458
  text: "nip back to the office will you"
  tasks:
    - "motion nip s | goal=to the office"
- id: hi-0459
  text: "get over here robot"
  tasks:
    - "motion get s | goal=here"
- id: hi-0460
  text: "go round to the side of the house"
  tasks:
    - "motion go s | goal=to the side of the house"
- id: hi-0461
  text: "scuttle back to your dock"
  tasks:
    - "motion scuttle s | goal=to your dock"
- id: hi-0462
  text: "waddle over to me"
  tasks:
    - "motion waddle s | goal=to me"
- id: hi-0463
  text: "budge up a bit"
  tasks:
    - "motion budge s | distance=a bit"
- id: hi-0464
  text: "go backwards slowly"
  tasks:
    - "motion go s | direction=backwards | manner=slowly"
- id: hi-0465
  text: "turn to the left ninety degrees please"
  tasks:
    - "motion turn s | direction=to the left | angle=ninety degrees"
- id: hi-0466
  text: "inch forward 10 cm"
  tasks:
    - "motion inch s | direction=forward | distance=10 cm"
- id: hi-0467
  text: "reverse a couple of feet"
  tasks:
    - "motion reverse s | distance=a couple of feet"
- id: hi-0468
  text: "shimmy to your right a little"
  tasks:
    - "motion shimmy s | direction=to your right | distance=a little"
- id: hi-0469
  text: "um hey robot so could you go to the utility room and see if the washing machine has finished and if it has take the clothes out and put them in the dryer and also switch the light off in there because nobody's using it"
  tasks:
    - "motion go s | goal=to the utility room"
    - "check_state see c | theme=the washing machine | state=finished"
    - "check_state has@2 c | theme=it->the washing machine"
    - "taking take dp | theme=the clothes"
    - "placing put dp | theme=them->the clothes | goal=in the dryer"
    - "switching switch s | theme=the light | state=off | location=in there->to the utility room"
  note: "'and also' ends the branch; the because-clause is a reason"
- id: hi-0470
  text: "right so first shut the chickens in and then bring the eggs in from the coop and after that if the hose is still on turn it off"
  tasks:
    - "closing shut s | theme=the chickens"
    - "bringing bring s | theme=the eggs | goal=in | source=from the coop"
    - "check_state is c | theme=the hose | state=on"
    - "switching turn dp | theme=it->the hose | state=off"
- id: hi-0471
  text: "can you pop into the nursery and check the baby monitor is on and if it isn't switch it on and then come back and tell me because im in the bath"
  tasks:
    - "motion pop s | goal=into the nursery"
    - "check_state check c | theme=the baby monitor | state=on"
    - "check_state is@2 c | theme=it->the baby monitor"
    - "switching switch dn | theme=it->the baby monitor | state=on@2"
    - "motion come s"
- id: hi-0472
  text: "ok so the plumber is coming at ten so could you open the side gate for him and also move the bikes out of the way and after that put the kettle on"
  tasks:
    - "opening open s | theme=the side gate | beneficiary=for him"
    - "bringing move s | theme=the bikes"
    - "switching put s | theme=the kettle | state=on"
  note: "the plumber's visit is context"
- id: hi-0473
  text: "so um i was thinking if its sunny could you take the cushions out to the garden and also bring the parasol up from the shed and after that open the patio doors"
  tasks:
    - "check_state its c | state=sunny"
    - "bringing take dp | theme=the cushions | goal=to the garden"
    - "bringing bring s | theme=the parasol | source=from the shed"
    - "opening open s | theme=the patio doors"
  note: "'and also' starts another request: only the take hangs on the sunny test"
- id: hi-0474
  text: "hey robot go upstairs and grab my charger off the bedside table and if my phone's there bring that too and then switch the bedroom lamp off"
  tasks:
    - "motion go s"
    - "taking grab s | theme=my charger | source=off the bedside table"
    - "check_state 's c | theme=my phone | location=there"
    - "bringing bring dp | theme=that->my phone"
    - "switching switch s | theme=the bedroom lamp | state=off"
- id: hi-0475
  text: "could you take the pizza out of the freezer because the kids are hungry and put it in the oven and also turn the oven on to two hundred"
  tasks:
    - "taking take s | theme=the pizza | source=out of the freezer"
    - "placing put s | theme=it->the pizza | goal=in the oven"
    - "switching turn s | theme=the oven | state=on"
- id: hi-0476
  text: "robot listen the dog's been out in the rain so get a towel from the utility room and bring it to the back door and after that close the back door"
  tasks:
    - "taking get s | theme=a towel | source=from the utility room"
    - "bringing bring s | theme=it->a towel | goal=to the back door"
    - "closing close s | theme=the back door"
- id: hi-0477
  text: "please go and find grandma's hearing aid its probably in the lounge and if you find it bring it to her in the kitchen and also turn the radio down in there"
  tasks:
    - "motion go s"
    - "searching find c | theme=grandma's hearing aid"
    - "check_state its c | location=in the lounge"
    - "searching find c | theme=it->grandma's hearing aid"
    - "bringing bring dp | theme=it->grandma's hearing aid | beneficiary=to her | location=in the kitchen"
    - "switching turn s | theme=the radio | state=down | location=in there"
  note: "'its probably in the lounge' is a hedge: a condition with nothing depending on it; the restated find merges into the first"
- id: hi-0478
  text: "ok after dinner can you clear the plates off the table and stack them by the sink and also wipe, no, just put the placemats in the drawer"
  tasks:
    - "taking clear s | theme=the plates | source=off the table"
    - "placing stack s | theme=them->the plates | goal=by the sink"
    - "placing put s | theme=the placemats | goal=in the drawer"
- id: hi-0479
  text: "The cat brought a mouse into the kitchen. Open the back door and shut the kitchen door behind you."
  tasks:
    - "opening Open s | theme=the back door"
    - "closing shut s | theme=the kitchen door"
  note: "narrative context: what the cat did is no task"
- id: hi-0480
  text: "the twins emptied the toy box all over the landing. put everything back in it"
  tasks:
    - "placing put s | theme=everything | goal=in it"
- id: hi-0481
  text: "Kofi switched the heating off when he left. Turn it back on please, it's cold."
  tasks:
    - "switching Turn s | theme=it | state=on"
- id: hi-0482
  text: "someone's taken the remote into the kitchen again. bring it back to the lounge"
  tasks:
    - "bringing bring s | theme=it | goal=to the lounge"
- id: hi-0483
  text: "My neighbour dropped off a casserole dish. Put it in the oven to keep warm."
  tasks:
    - "placing Put s | theme=it | goal=in the oven"
- id: hi-0484
  text: "i opened the garage earlier to get the mower out and forgot to shut it. shut it now will you"
  tasks:
    - "closing shut@2 s | theme=it"
  note: "what the speaker forgot to do is context: the first 'shut' is no task"
- id: hi-0485
  text: "The kids have hidden my car keys for a joke. Find them, please."
  tasks:
    - "searching Find s | theme=them"
- id: hi-0486
  text: "I might have left the tap running in the bathroom. Check it and turn it off if it is."
  tasks:
    - "check_state left c | theme=the tap | state=running | location=in the bathroom"
    - "check_state Check c | theme=it->the tap"
    - "switching turn dp | theme=it->the tap | state=off"
    - "check_state is c"
  note: "a hedge about what the speaker did is a condition; 'check it' and 'if it is' restate it and merge"
- id: hi-0487
  text: "try to get the kite out of the apple tree with the broom otherwise just leave it and come in"
  tasks:
    - "taking get c | theme=the kite | source=out of the apple tree"
    - "motion come dn | goal=in"
  note: "'just leave it' is no task"
- id: hi-0488
  text: "Switch on the electric fire in the lounge. If it trips the fuse, bring me the torch from under the stairs."
  tasks:
    - "switching Switch c | state=on | theme=the electric fire | location=in the lounge"
    - "bringing bring dn | beneficiary=me | theme=the torch | source=from under the stairs"
  note: "'if it trips the fuse' is the switching's own failure"
- id: hi-0489
  text: "open the patio umbrella and if it wont go up put it back in the shed"
  tasks:
    - "opening open c | theme=the patio umbrella"
    - "placing put dn | theme=it->the patio umbrella | goal=in the shed"
- id: hi-0490
  text: "Take the recycling crate to the kerb. Should you not manage it, just leave it by the gate."
  tasks:
    - "bringing Take c | theme=the recycling crate | goal=to the kerb"
    - "placing leave dn | theme=it->the recycling crate | goal=by the gate"
- id: hi-0491
  text: "robot try and find the spare bulbs in the garage, failing that have a look in the kitchen cupboard, and either way switch the garage light off after"
  tasks:
    - "searching find c | theme=the spare bulbs | location=in the garage"
    - "searching look dn | location=in the kitchen cupboard"
    - "switching switch s | theme=the garage light | state=off"
- id: hi-0492
  text: "try to turn the shower on for Wren and if it doesnt heat up run her a bath instead"
  tasks:
    - "switching turn c | theme=the shower | state=on | beneficiary=for Wren"
  note: "running a bath is no task type: the else-branch is empty"
- id: hi-0493
  text: "see if you can plug the fairy lights in by the window if not put them on the windowsill"
  tasks:
    - "switching plug c | theme=the fairy lights | location=by the window"
    - "placing put dn | theme=them->the fairy lights | goal=on the windowsill"
- id: hi-0494
  text: "Bring me my green scarf from the hall. If it's wet, bring me the grey one instead."
  tasks:
    - "bringing Bring dn | beneficiary=me | theme=my green scarf | source=from the hall"
    - "check_state 's c | theme=it->my green scarf | state=wet"
    - "bringing bring dp | beneficiary=me | theme=the grey one"
- id: hi-0495
  text: "leave the mail on the hall table but if there's a parcel for me just bring it up to the office instead"
  tasks:
    - "placing leave dn | theme=the mail | goal=on the hall table"
    - "check_state 's c | theme=a parcel | beneficiary=for me"
    - "bringing bring dp | theme=it->a parcel | goal=to the office"
- id: hi-0496
  text: "put the kids' wellies on the rack, and if they're muddy, stand them on the doormat outside instead"
  tasks:
    - "placing put dn | theme=the kids' wellies | goal=on the rack"
    - "check_state 're c | theme=they->the kids' wellies | state=muddy"
    - "placing stand dp | theme=them->the kids' wellies | goal=on the doormat outside"
- id: hi-0497
  text: "Turn the big fan on in the bedroom. If Hana's asleep already, just open the window a crack instead."
  tasks:
    - "switching Turn dn | theme=the big fan | state=on | location=in the bedroom"
    - "check_state 's c | theme=Hana | state=asleep"
    - "opening open dp | theme=the window"
- id: hi-0498
  text: "take the bird seed out to the feeder, but if the squirrels are on it, just leave the bag on the patio"
  tasks:
    - "bringing take dn | theme=the bird seed | goal=to the feeder"
    - "check_state are c | theme=the squirrels | location=on it"
    - "placing leave dp | theme=the bag | goal=on the patio"
- id: hi-0499
  text: "get me the big torch from the car and if the batteries are flat just grab me a candle from the drawer"
  tasks:
    - "bringing get dn | beneficiary=me | theme=the big torch | source=from the car"
    - "check_state are c | theme=the batteries | state=flat"
    - "bringing grab dp | beneficiary=me | theme=a candle | source=from the drawer"
- id: hi-0500
  text: "switch the heated blanket on if grandma's in bed, or put a hot water bottle in her bed if she's not"
  tasks:
    - "switching switch dp | theme=the heated blanket | state=on"
    - "check_state 's c | theme=grandma | location=in bed"
    - "placing put dn | theme=a hot water bottle | goal=in her bed"
    - "check_state 's c | theme=she->grandma"
- id: hi-0501
  text: "Leave the porch light on if Femi is still out, or switch it off if not."
  tasks:
    - "check_state is c | theme=Femi | state=out"
    - "switching switch dn | theme=it | state=off"
  note: "'leave the porch light on' asks for no change, so the positive branch is empty; 'it' names the light of that clause, which is no argument"
- id: hi-0502
  text: "give the plant on the windowsill some water, no, move the plant into the sun if it's in the shade or leave it if not"
  tasks:
    - "bringing move dp | theme=the plant | goal=into the sun"
    - "check_state 's c | theme=it->the plant | location=in the shade"
- id: hi-0503
  text: "pop the towels in the airing cupboard if they're dry, or hang them on the rail if they aren't"
  tasks:
    - "placing pop dp | theme=the towels | goal=in the airing cupboard"
    - "check_state 're c | theme=they->the towels | state=dry"
    - "placing hang dn | theme=them->the towels | goal=on the rail"
    - "check_state are c | theme=they->the towels"
- id: hi-0504
  text: "is the back bedroom radiator on? if so turn it down. either way shut the back bedroom door"
  tasks:
    - "check_state is c | theme=the back bedroom radiator | state=on"
    - "switching turn dp | theme=it->the back bedroom radiator | state=down"
    - "closing shut s | theme=the back bedroom door"
- id: hi-0505
  text: "if the dishwasher's finished open it to let the steam out, regardless put the kettle on afterwards"
  tasks:
    - "check_state finished c | theme=the dishwasher"
    - "opening open dp | theme=it->the dishwasher"
    - "switching put s | theme=the kettle | state=on"
- id: hi-0506
  text: "look under the sofa for the tv remote and if you find it bring it here, whatever happens switch the tv off at the wall"
  tasks:
    - "searching look c | location=under the sofa | theme=the tv remote"
    - "searching find c | theme=it->the tv remote"
    - "bringing bring dp | theme=it->the tv remote | goal=here"
    - "switching switch s | theme=the tv | state=off"
- id: hi-0507
  text: "If the dog's in the garden, bring him in. If not, check the garage. In any case close the garden gate."
  tasks:
    - "check_state 's c | theme=the dog | location=in the garden"
    - "bringing bring dp | theme=him->the dog | goal=in"
    - "searching check dn | location=the garage"
    - "closing close s | theme=the garden gate"
- id: hi-0508
  text: "i reckon the kids have left the playroom light on. if they have, turn it off. if they haven't, don't bother"
  tasks:
    - "check_state left c | theme=the playroom light | state=on"
    - "check_state have c"
    - "switching turn dp | theme=it->the playroom light | state=off"
    - "check_state have c"
- id: hi-0509
  text: "the fruit bowl might be empty. if it is, bring the bananas up from the kitchen"
  tasks:
    - "check_state be c | theme=the fruit bowl | state=empty"
    - "check_state is c | theme=it->the fruit bowl"
    - "bringing bring dp | theme=the bananas | source=from the kitchen"
- id: hi-0510
  text: "Check if we've got any milk. If we have, put some in grandpa's tea. If we haven't, bring him some juice."
  tasks:
    - "check_state Check c | theme=any milk"
    - "check_state have c"
    - "placing put dp | theme=some->any milk | goal=in grandpa's tea"
    - "check_state have c"
    - "bringing bring dn | beneficiary=him | theme=some juice"
- id: hi-0511
  text: "back up a bit and then turn left and go into the kitchen"
  tasks:
    - "motion back s | distance=a bit"
    - "motion turn s | direction=left"
    - "motion go s | goal=into the kitchen"
- id: hi-0512
  text: "robot youre too close to the stairs, reverse a metre please"
  tasks:
    - "motion reverse s | distance=a metre"
- id: hi-0513
  text: "turn round and grab the tea towel off the oven door behind you"
  tasks:
    - "motion turn s | direction=round"
    - "taking grab s | theme=the tea towel | source=off the oven door behind you"
- id: hi-0514
  text: "go forward about two metres and open the cupboard on your left"
  tasks:
    - "motion go s | direction=forward | distance=two metres"
    - "opening open s | theme=the cupboard on your left"
- id: hi-0515
  text: "if the door is shut back up and wait, no, just back up a little"
  tasks:
    - "check_state is c | theme=the door | state=shut"
    - "motion back@2 dp | distance=a little"
  note: "the self-correction keeps only the second back"
- id: hi-0516
  text: "shuffle a bit to the right so the hoover can get past"
  tasks:
    - "motion shuffle s | distance=a bit | direction=to the right"
- id: hi-0517
  text: "rotate to face the window and turn the lamp next to it on"
  tasks:
    - "motion rotate s"
    - "switching turn s | theme=the lamp next to it | state=on"
  note: "facing a thing is no direction word: the rotate has no argument"
- id: hi-0518
  text: "drive forward half a metre then pick up the ball"
  tasks:
    - "motion drive s | direction=forward | distance=half a metre"
    - "taking pick s | theme=the ball"
- id: hi-0519
  text: "um spin around and like come over to the sofa"
  tasks:
    - "motion spin s | direction=around"
    - "motion come s | goal=to the sofa"
- id: hi-0520
  text: "step back two paces youre on the rug"
  tasks:
    - "motion step s | direction=back | distance=two paces"
