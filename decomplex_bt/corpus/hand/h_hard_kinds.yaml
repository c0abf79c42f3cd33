# Hand-written corpus H: the hard dependency kinds of issue 16 again, in new wordings
# and rooms (garage, garden, office, nursery, laundry, bathroom, balcony, car, shed):
# an implicit negative after a plain command ("if that fails", "if it won't", "if
# that doesn't work", "no luck?"), "try to X, otherwise Y", a later condition that
# makes an earlier request the else-branch ("instead", "just"), "X if C, or Y if
# not", branch ends ("in any case", "either way", "whatever happens", "regardless",
# "afterwards", "no matter what"), restated conditions across sentences that merge
# ("see whether ... If it is not, ...", "there may be ... If there is some, ...",
# "look for X. If you find it ... If you don't find any ..."), narrative context with
# a task verb that is no task, conditions stated after their dependents, and two
# conditions each with its own dependent. The gold is what a person means.
# Markup: see decomplex_bt/corpus/README.md and docs/annotation.md.
- id: hh-0001
  text: "Start the lawnmower. If it won't start, bring the petrol can from the shed."
  tasks:
    - "switching Start c | theme=the lawnmower"
    - "bringing bring dn | theme=the petrol can | source=from the shed"
  note: "implicit negative: the failure clause carries no task"
- id: hh-0002
  text: "Unlock the back door. If that fails, open the kitchen window for the cat."
  tasks:
    - "opening Unlock c | theme=the back door"
    - "opening open dn | theme=the kitchen window | beneficiary=for the cat"
- id: hh-0003
  text: "Switch the dishwasher on. If it doesn't come on, put the dirty plates in the sink."
  tasks:
    - "switching Switch c | theme=the dishwasher | state=on"
    - "placing put dn | theme=the dirty plates | goal=in the sink"
- id: hh-0004
  text: "Open the skylight in the loft. If it won't budge, switch on the loft fan."
  tasks:
    - "opening Open c | theme=the skylight | location=in the loft"
    - "switching switch dn | state=on | theme=the loft fan"
- id: hh-0005
  text: "Take the bike down from the hooks in the garage. If you can't reach it, bring me the step ladder."
  tasks:
    - "taking Take c | theme=the bike | source=from the hooks in the garage"
    - "bringing bring dn | beneficiary=me | theme=the step ladder"
- id: hh-0006
  text: "Power up the projector in the office. If that doesn't work, bring my laptop to the meeting room."
  tasks:
    - "switching Power c | state=up | theme=the projector | location=in the office"
    - "bringing bring dn | theme=my laptop | goal=to the meeting room"
- id: hh-0007
  text: "Close the car windows. If they won't go up, bring the car cover from the garage."
  tasks:
    - "closing Close c | theme=the car windows"
    - "bringing bring dn | theme=the car cover | source=from the garage"
- id: hh-0008
  text: "put the ice cream in the freezer and if it doesnt fit leave it in the cool box"
  tasks:
    - "placing put c | theme=the ice cream | goal=in the freezer"
    - "placing leave dn | theme=it->the ice cream | goal=in the cool box"
- id: hh-0009
  text: "Turn on the bathroom heater. If nothing happens, hand me the thick towel instead."
  tasks:
    - "switching Turn c | state=on | theme=the bathroom heater"
    - "bringing hand dn | beneficiary=me | theme=the thick towel"
- id: hh-0010
  text: "Carry the paddling pool to the lawn. If it's too heavy for you, just bring the hose."
  tasks:
    - "bringing Carry dn | theme=the paddling pool | goal=to the lawn"
    - "check_state 's c | theme=it->the paddling pool | state=heavy"
    - "bringing bring dp | theme=the hose"
  note: "'too heavy' is a condition of its own (as in the other files), and 'just' makes the carry its else-branch"
- id: hh-0011
  text: "Open the jar of honey. If the lid won't budge, give it to dad."
  tasks:
    - "opening Open c | theme=the jar of honey"
    - "bringing give dn | theme=it->the jar of honey | beneficiary=to dad"
- id: hh-0012
  text: "Switch off the alarm in the hall; if you can't, close the hall door."
  tasks:
    - "switching Switch c | state=off | theme=the alarm | location=in the hall"
    - "closing close dn | theme=the hall door"
- id: hh-0013
  text: "Restart the router in the study. No luck? Then bring me the cable from the drawer."
  tasks:
    - "switching Restart c | theme=the router | location=in the study"
    - "bringing bring dn | beneficiary=me | theme=the cable | source=from the drawer"
  note: "'no luck?' is a bare failure question"
- id: hh-0014
  text: "Get the kite down from the apple tree. If that's not possible, bring me the long rake."
  tasks:
    - "taking Get c | theme=the kite | source=from the apple tree"
    - "bringing bring dn | beneficiary=me | theme=the long rake"
- id: hh-0015
  text: "Fetch the paint tin from the top shelf of the garage, and if you can't get at it, come and tell me in the living room."
  tasks:
    - "bringing Fetch c | theme=the paint tin | source=from the top shelf of the garage"
    - "motion come dn | goal=in the living room"
  note: "telling is no task type"
- id: hh-0016
  text: "Close the nursery blinds. If they jam, switch off the big light in there."
  tasks:
    - "closing Close c | theme=the nursery blinds"
    - "switching switch dn | state=off | theme=the big light | location=in there"
- id: hh-0017
  text: "Lock the shed. If the padlock won't close, put the tools in the garage."
  tasks:
    - "closing Lock c | theme=the shed"
    - "placing put dn | theme=the tools | goal=in the garage"
- id: hh-0018
  text: "Open the washing machine door. If it won't open, switch the machine off and bring me the manual."
  tasks:
    - "opening Open c | theme=the washing machine door"
    - "switching switch dn | theme=the machine | state=off"
    - "bringing bring dn | beneficiary=me | theme=the manual"
- id: hh-0019
  text: "Switch on the patio heater, and if that doesn't work, bring the blankets out to the balcony."
  tasks:
    - "switching Switch c | state=on | theme=the patio heater"
    - "bringing bring dn | theme=the blankets | goal=to the balcony"
- id: hh-0020
  text: "Open the garage door with the remote. In case it fails, open the side door."
  tasks:
    - "opening Open c | theme=the garage door"
    - "opening open dn | theme=the side door"
- id: hh-0021
  text: "Go to the car and open the boot. If it won't open, come back to the porch."
  tasks:
    - "motion Go s | goal=to the car"
    - "opening open c | theme=the boot"
    - "motion come dn | goal=to the porch"
  note: "the failure clause is about the last request"
- id: hh-0022
  text: "Turn the sprinkler on in the front garden. If it doesn't run, fetch the watering can."
  tasks:
    - "switching Turn c | theme=the sprinkler | state=on | location=in the front garden"
    - "bringing fetch dn | theme=the watering can"
- id: hh-0023
  text: "Pick up the glass from under the table. If it's broken, don't touch it, bring me the dustpan."
  tasks:
    - "taking Pick dn | theme=the glass | source=from under the table"
    - "check_state 's c | theme=it->the glass | state=broken"
    - "bringing bring dp | beneficiary=me | theme=the dustpan"
  note: "a real condition after the request: the pick is its other branch; 'don't touch it' is no task"
- id: hh-0024
  text: "Hang the shirts in the wardrobe. If there's no room, lay them on the bed."
  tasks:
    - "placing Hang dp | theme=the shirts | goal=in the wardrobe"
    - "check_state 's c | theme=room"
    - "placing lay dn | theme=them->the shirts | goal=on the bed"
  note: "a negated later condition: is there room? the hang is its positive branch, the lay its negative one"
- id: hh-0025
  text: "Try to open the attic hatch, otherwise bring the ladder up to the landing."
  tasks:
    - "opening open c | theme=the attic hatch"
    - "bringing bring dn | theme=the ladder | goal=to the landing"
- id: hh-0026
  text: "try and switch the pond pump on otherwise just switch the fountain light off"
  tasks:
    - "switching switch c | theme=the pond pump | state=on"
    - "switching switch dn | theme=the fountain light | state=off"
- id: hh-0027
  text: "Please try to find the tv remote, otherwise switch the tv on at the set."
  tasks:
    - "searching find c | theme=the tv remote"
    - "switching switch dn | theme=the tv | state=on"
- id: hh-0028
  text: "Try to close the shed roof hatch. Otherwise put a tarp over the bikes."
  tasks:
    - "closing close c | theme=the shed roof hatch"
    - "placing put dn | theme=a tarp | goal=over the bikes"
- id: hh-0029
  text: "Could you try to take the wet clothes off the line, otherwise close the balcony door at least?"
  tasks:
    - "taking take c | theme=the wet clothes | source=off the line"
    - "closing close dn | theme=the balcony door"
- id: hh-0030
  text: "Try to get the printer going; otherwise bring me the spare cartridge from the office cupboard."
  tasks:
    - "switching get c | theme=the printer | state=going"
    - "bringing bring dn | beneficiary=me | theme=the spare cartridge | source=from the office cupboard"
- id: hh-0031
  text: "Try unlocking the front gate, otherwise hand the key to Omar."
  tasks:
    - "opening unlocking c | theme=the front gate"
    - "bringing hand dn | theme=the key | beneficiary=to Omar"
- id: hh-0032
  text: "Attempt to open the bottle of wine, otherwise put it back in the rack."
  tasks:
    - "opening open c | theme=the bottle of wine"
    - "placing put dn | theme=it->the bottle of wine | goal=in the rack"
- id: hh-0033
  text: "Try to switch the bathroom fan off, or else shut the bathroom door."
  tasks:
    - "switching switch c | theme=the bathroom fan | state=off"
    - "closing shut dn | theme=the bathroom door"
- id: hh-0034
  text: "See if you can lift the cat basket onto the car seat, otherwise leave it by the front door."
  tasks:
    - "placing lift c | theme=the cat basket | goal=onto the car seat"
    - "placing leave dn | theme=it->the cat basket | goal=by the front door"
  note: "'see if you can X' is an attempt: X is the conditional, 'see' no check of its own"
- id: hh-0035
  text: "Try to grab the ball from behind the radiator. Failing that, bring Sam his other ball."
  tasks:
    - "taking grab c | theme=the ball | source=from behind the radiator"
    - "bringing bring dn | beneficiary=Sam | theme=his other ball"
- id: hh-0036
  text: "Try to put the big pot in the dishwasher, otherwise leave it in the sink to soak."
  tasks:
    - "placing put c | theme=the big pot | goal=in the dishwasher"
    - "placing leave dn | theme=it->the big pot | goal=in the sink"
- id: hh-0037
  text: "try to open the window in the nursery a bit otherwise switch on the fan in there"
  tasks:
    - "opening open c | theme=the window | location=in the nursery"
    - "switching switch dn | state=on | theme=the fan | location=in there->in the nursery"
- id: hh-0038
  text: "Try and find my swimming goggles in the bathroom; otherwise bring me my old pair from the garage."
  tasks:
    - "searching find c | theme=my swimming goggles | location=in the bathroom"
    - "bringing bring dn | beneficiary=me | theme=my old pair | source=from the garage"
- id: hh-0039
  text: "Try to turn the heating down, otherwise open the bedroom window."
  tasks:
    - "switching turn c | theme=the heating | state=down"
    - "opening open dn | theme=the bedroom window"
- id: hh-0040
  text: "Put the bikes in the garage, but if the car is in there, leave them under the carport instead."
  tasks:
    - "placing Put dn | theme=the bikes | goal=in the garage"
    - "check_state is c | theme=the car | location=in there"
    - "placing leave dp | theme=them->the bikes | goal=under the carport"
  note: "'instead': the first request is the else-branch of the later condition"
- id: hh-0041
  text: "Switch on the big light in the lounge. If grandpa is napping, just switch on the reading lamp instead."
  tasks:
    - "switching Switch dn | state=on | theme=the big light | location=in the lounge"
    - "check_state is c | theme=grandpa | state=napping"
    - "switching switch dp | state=on | theme=the reading lamp"
- id: hh-0042
  text: "Bring the laundry basket up to my room. If it's too full, just bring me the towels."
  tasks:
    - "bringing Bring dn | theme=the laundry basket | goal=to my room"
    - "check_state 's c | theme=it->the laundry basket | state=full"
    - "bringing bring dp | beneficiary=me | theme=the towels"
- id: hh-0043
  text: "Open the balcony door to air the room, but if it's raining, open the small kitchen window instead."
  tasks:
    - "opening Open dn | theme=the balcony door"
    - "check_state 's c | theme=it | state=raining"
    - "opening open dp | theme=the small kitchen window"
- id: hh-0044
  text: "Leave the groceries on the counter. If the milk is among them, put it in the fridge instead."
  tasks:
    - "placing Leave dn | theme=the groceries | goal=on the counter"
    - "check_state is c | theme=the milk | location=among them->the groceries"
    - "placing put dp | theme=it->the milk | goal=in the fridge"
  note: "the milk goes to the fridge instead of the counter"
- id: hh-0045
  text: "Take the rubbish out to the big bin; if the bin is full, put the bag in the garage instead."
  tasks:
    - "bringing Take dn | theme=the rubbish | goal=to the big bin"
    - "check_state is c | theme=the bin | state=full"
    - "placing put dp | theme=the bag | goal=in the garage"
- id: hh-0046
  text: "Hang the coats in the hall cupboard. If the cupboard is locked, just lay them over the banister."
  tasks:
    - "placing Hang dn | theme=the coats | goal=in the hall cupboard"
    - "check_state is c | theme=the cupboard | state=locked"
    - "placing lay dp | theme=them->the coats | goal=over the banister"
- id: hh-0047
  text: "Give the baby her bottle, but if she's asleep, put the bottle in the fridge instead."
  tasks:
    - "bringing Give dn | beneficiary=the baby | theme=her bottle"
    - "check_state 's c | theme=she->the baby | state=asleep"
    - "placing put dp | theme=the bottle | goal=in the fridge"
- id: hh-0048
  text: "turn the radio on in the garage but if dad is on the phone just bring it to the workshop instead"
  tasks:
    - "switching turn dn | theme=the radio | state=on | location=in the garage"
    - "check_state is c | theme=dad | location=on the phone"
    - "bringing bring dp | theme=it->the radio | goal=to the workshop"
- id: hh-0049
  text: "Fetch my big suitcase from the attic. If it's too heavy, just bring the small one."
  tasks:
    - "bringing Fetch dn | theme=my big suitcase | source=from the attic"
    - "check_state 's c | theme=it->my big suitcase | state=heavy"
    - "bringing bring dp | theme=the small one"
- id: hh-0050
  text: "Water the plants on the balcony with the hose, but if it's freezing out there, just move them into the kitchen instead."
  tasks:
    - "check_state 's c | state=freezing | location=out there"
    - "placing move dp | theme=them | goal=into the kitchen"
  note: "watering is no task type, so there is no first request to turn into the else-branch"
- id: hh-0051
  text: "Put the cushions on the garden bench. If they are wet, put them on the radiator instead."
  tasks:
    - "placing Put dn | theme=the cushions | goal=on the garden bench"
    - "check_state are c | theme=they->the cushions | state=wet"
    - "placing put dp | theme=them->the cushions | goal=on the radiator"
- id: hh-0052
  text: "Carry the dog's bed out to the porch, but if the dog is sleeping in it, just leave it."
  tasks:
    - "bringing Carry dn | theme=the dog's bed | goal=to the porch"
    - "check_state is c | theme=the dog | state=sleeping"
  note: "'just leave it' is no task: the carry is the else-branch, nothing happens otherwise"
- id: hh-0053
  text: "Bring me the blue mug from the cupboard. If it isn't clean, just bring any mug instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the blue mug | source=from the cupboard"
    - "check_state is c | theme=it->the blue mug | state=clean"
    - "bringing bring dn | theme=any mug"
  note: "a negated later condition: the alternative is the negative branch, the first request the positive one"
- id: hh-0054
  text: "Switch the floor lamp on for mum. If the bulb isn't working, just open the curtains instead."
  tasks:
    - "switching Switch dp | theme=the floor lamp | state=on | beneficiary=for mum"
    - "check_state is c | theme=the bulb | state=working"
    - "opening open dn | theme=the curtains"
- id: hh-0055
  text: "Put the flowers on the dining table. If the vase isn't on the windowsill, put them in the sink instead."
  tasks:
    - "placing Put dp | theme=the flowers | goal=on the dining table"
    - "check_state is c | theme=the vase | location=on the windowsill"
    - "placing put dn | theme=them->the flowers | goal=in the sink"
- id: hh-0056
  text: "Take the dog out to the garden, but if the gate isn't shut, just take him to the porch instead."
  tasks:
    - "bringing Take dp | theme=the dog | goal=to the garden"
    - "check_state is c | theme=the gate | state=shut"
    - "bringing take dn | theme=him->the dog | goal=to the porch"
- id: hh-0057
  text: "Bring me the newspaper from the porch. If you can't find it, bring me a magazine from the rack instead."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the newspaper | source=from the porch"
    - "searching find c | theme=it->the newspaper"
    - "bringing bring dn | beneficiary=me | theme=a magazine | source=from the rack"
  note: "the first bring depends on the implied search: the find is the condition"
- id: hh-0058
  text: "Hand Lucy her school bag. If you can't see it in the hall, give her the spare one from the cupboard instead."
  tasks:
    - "bringing Hand dp | beneficiary=Lucy | theme=her school bag"
    - "searching see c | theme=it->her school bag | location=in the hall"
    - "bringing give dn | beneficiary=her->Lucy | theme=the spare one | source=from the cupboard"
- id: hh-0059
  text: "Plug the phone charger in by the bed, but if the socket there is broken, just leave the charger on the nightstand."
  tasks:
    - "check_state is c | theme=the socket there | state=broken"
    - "placing leave dp | theme=the charger | goal=on the nightstand"
  note: "plugging in is no task of the nine types here; the leave is the condition's positive branch"
- id: hh-0060
  text: "Serve the kids their juice in the garden. If the wasps are out, bring it to the kitchen table instead."
  tasks:
    - "bringing Serve dn | beneficiary=the kids | theme=their juice | location=in the garden"
    - "check_state are c | theme=the wasps | state=out"
    - "bringing bring dp | theme=it->their juice | goal=to the kitchen table"
- id: hh-0061
  text: "Shut the cat in the utility room. If she is already outside, just close the cat flap instead."
  tasks:
    - "closing Shut dn | theme=the cat | location=in the utility room"
    - "check_state is c | theme=she->the cat | state=outside"
    - "closing close dp | theme=the cat flap"
- id: hh-0062
  text: "Switch the bedside lamp off if Maya is asleep, or close her door if she isn't."
  tasks:
    - "switching Switch dp | theme=the bedside lamp | state=off"
    - "check_state is c | theme=Maya | state=asleep"
    - "closing close dn | theme=her door"
    - "check_state is c | theme=she->Maya"
  note: "'or ... if she isn't': the second request is the negative branch; the restatement merges"
- id: hh-0063
  text: "Bring the deck chairs onto the lawn if it's sunny, or stack them in the shed if not."
  tasks:
    - "bringing Bring dp | theme=the deck chairs | goal=onto the lawn"
    - "check_state 's c | theme=it | state=sunny"
    - "placing stack dn | theme=them->the deck chairs | goal=in the shed"
  note: "bare 'if not' carries no task"
- id: hh-0064
  text: "Open the garage for Ravi if his car is outside, or put his parcel on the porch if it isn't."
  tasks:
    - "opening Open dp | theme=the garage | beneficiary=for Ravi"
    - "check_state is c | theme=his car | location=outside"
    - "placing put dn | theme=his parcel | goal=on the porch"
    - "check_state is c | theme=it->his car"
- id: hh-0065
  text: "turn the hot tub heater on if the lid is on or switch the pump off if its not"
  tasks:
    - "switching turn dp | theme=the hot tub heater | state=on"
    - "check_state is c | theme=the lid | state=on@2"
    - "switching switch dn | theme=the pump | state=off"
    - "check_state its c"
- id: hh-0066
  text: "Fetch the sun cream from the bathroom if we have some, or bring me a hat if we don't."
  tasks:
    - "bringing Fetch dp | theme=the sun cream | source=from the bathroom"
    - "check_state have c | theme=some->the sun cream"
    - "bringing bring dn | beneficiary=me | theme=a hat"
    - "check_state do c"
  note: "'if we don't' restates 'if we have some' with the auxiliary: it merges"
- id: hh-0067
  text: "Put the wet boots by the radiator if the heating is on, or stand them on the porch if it isn't."
  tasks:
    - "placing Put dp | theme=the wet boots | goal=by the radiator"
    - "check_state is c | theme=the heating | state=on"
    - "placing stand dn | theme=them->the wet boots | goal=on the porch"
    - "check_state is c | theme=it->the heating"
- id: hh-0068
  text: "Take the tablet to Noah if he has finished his homework, or leave it on the charger if not."
  tasks:
    - "bringing Take dp | theme=the tablet | beneficiary=to Noah"
    - "check_state finished c | theme=his homework"
    - "placing leave dn | theme=it->the tablet | goal=on the charger"
- id: hh-0069
  text: "Close the greenhouse vents if it is cold, or open them wide if it is not."
  tasks:
    - "closing Close dp | theme=the greenhouse vents"
    - "check_state is c | theme=it | state=cold"
    - "opening open dn | theme=them->the greenhouse vents"
    - "check_state is c | theme=it"
- id: hh-0070
  text: "Bring the washing in off the line if it's dry, or leave it out there if it's not dry yet."
  tasks:
    - "bringing Bring dp | theme=the washing | goal=in | source=off the line"
    - "check_state 's c | theme=it->the washing | state=dry"
    - "check_state 's c | theme=it->the washing | state=dry@2"
  note: "'leave it out there' is no task: the negative branch is empty; the restatement merges"
- id: hh-0071
  text: "Switch the baby monitor on if Zoe is in her cot, or bring the monitor to me if she isn't."
  tasks:
    - "switching Switch dp | theme=the baby monitor | state=on"
    - "check_state is c | theme=Zoe | location=in her cot"
    - "bringing bring dn | theme=the monitor | beneficiary=to me"
    - "check_state is c | theme=she->Zoe"
- id: hh-0072
  text: "Put the pizza boxes in the recycling if they're empty, or stick them in the fridge if they're not."
  tasks:
    - "placing Put dp | theme=the pizza boxes | goal=in the recycling"
    - "check_state 're c | theme=they->the pizza boxes | state=empty"
    - "placing stick dn | theme=them->the pizza boxes | goal=in the fridge"
    - "check_state 're c | theme=they->the pizza boxes"
- id: hh-0073
  text: "If the car is unlocked, lock it, otherwise check the boot is shut. In any case, bring the car keys back inside."
  tasks:
    - "check_state is c | theme=the car | state=unlocked"
    - "closing lock dp | theme=it->the car"
    - "check_state check dn | theme=the boot | state=shut"
    - "bringing bring s | theme=the car keys | goal=inside"
  note: "'in any case' ends the branch"
- id: hh-0074
  text: "Look for the dog's ball in the garden; if you find it, put it in his basket. Either way, close the garden gate."
  tasks:
    - "searching Look c | theme=the dog's ball | location=in the garden"
    - "searching find c | theme=it->the dog's ball"
    - "placing put dp | theme=it->the dog's ball | goal=in his basket"
    - "closing close s | theme=the garden gate"
- id: hh-0075
  text: "If the bath is full, turn the taps off, and whatever happens, bring me my robe."
  tasks:
    - "check_state is c | theme=the bath | state=full"
    - "switching turn dp | theme=the taps | state=off"
    - "bringing bring s | beneficiary=me | theme=my robe"
- id: hh-0076
  text: "If the printer tray is empty, put some paper in it. Regardless, switch the printer on afterwards."
  tasks:
    - "check_state is c | theme=the printer tray | state=empty"
    - "placing put dp | theme=some paper | goal=in it->the printer tray"
    - "switching switch s | theme=the printer | state=on"
- id: hh-0077
  text: "Is the hamster cage open? If it is, close it, and if it isn't, give the hamster some water. Either way, switch the playroom light off."
  tasks:
    - "check_state Is c | theme=the hamster cage | state=open"
    - "check_state is c | theme=it->the hamster cage"
    - "closing close dp | theme=it->the hamster cage"
    - "check_state is c | theme=it->the hamster cage"
    - "bringing give dn | beneficiary=the hamster | theme=some water"
    - "switching switch s | theme=the playroom light | state=off"
- id: hh-0078
  text: "Try to open the shed with the small key, otherwise bring me the bolt cutters; afterwards, switch the garden lights on."
  tasks:
    - "opening open c | theme=the shed"
    - "bringing bring dn | beneficiary=me | theme=the bolt cutters"
    - "switching switch s | theme=the garden lights | state=on"
- id: hh-0079
  text: "if the kids are still in the bath keep the heater on otherwise switch it off and then no matter what close the bathroom window"
  tasks:
    - "check_state are c | theme=the kids | location=in the bath"
    - "switching switch dn | theme=it | state=off"
    - "closing close s | theme=the bathroom window"
  note: "'keep the heater on' asks for no change: no task"
- id: hh-0080
  text: "See if there's any post in the letterbox and if there is bring it to the office. Then, regardless, lock the front door."
  tasks:
    - "check_state See c | theme=any post | location=in the letterbox"
    - "check_state is c"
    - "bringing bring dp | theme=it->any post | goal=to the office"
    - "closing lock s | theme=the front door"
- id: hh-0081
  text: "If the dryer has finished, take the towels out, otherwise switch it on for another half hour; in either case, put the basket next to it."
  tasks:
    - "check_state finished c | theme=the dryer"
    - "taking take dp | theme=the towels"
    - "switching switch dn | theme=it->the dryer | state=on"
    - "placing put s | theme=the basket | goal=next to it->the dryer"
- id: hh-0082
  text: "If the paddling pool is still out, empty it and bring it into the shed; whatever happens, coil the hose and hang it on its hook."
  tasks:
    - "check_state is c | theme=the paddling pool | state=out"
    - "bringing bring dp | theme=it->the paddling pool | goal=into the shed"
    - "placing hang s | theme=it | goal=on its hook"
  note: "emptying and coiling are no task types"
- id: hh-0083
  text: "If Grandma is awake, bring her the paper, and if she's asleep, switch her radio off. In both cases close her door quietly."
  tasks:
    - "check_state is c | theme=Grandma | state=awake"
    - "bringing bring dp | beneficiary=her->Grandma | theme=the paper"
    - "check_state 's c | theme=she->Grandma | state=asleep"
    - "switching switch dp | theme=her radio | state=off"
    - "closing close s | theme=her door"
  note: "'asleep' is no restatement of 'awake' (the state differs): two conditions"
- id: hh-0084
  text: "Try to start the dishwasher, and if it won't start, put the plates back in the sink; either way, turn the kitchen light off."
  tasks:
    - "switching start c | theme=the dishwasher"
    - "switching start c | theme=it->the dishwasher"
    - "placing put dn | theme=the plates | goal=in the sink"
    - "switching turn s | theme=the kitchen light | state=off"
  note: "'if it won't start' restates the command's outcome: it merges"
- id: hh-0085
  text: "Check if the oven is still on, switch it off if it is, and then, in any case, open the kitchen window."
  tasks:
    - "check_state Check c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
    - "check_state is c | theme=it->the oven"
    - "opening open s | theme=the kitchen window"
- id: hh-0086
  text: "If the rabbit hutch door is open, shut it. Whatever happens, bring the rabbit food back to the garage."
  tasks:
    - "check_state is c | theme=the rabbit hutch door | state=open"
    - "closing shut dp | theme=it->the rabbit hutch door"
    - "bringing bring s | theme=the rabbit food | goal=to the garage"
- id: hh-0087
  text: "Look for my laptop charger in the study, and if you can't find it, look in the bedroom; either way, switch the study lamp off afterwards."
  tasks:
    - "searching Look c | theme=my laptop charger | location=in the study"
    - "searching find c | theme=it->my laptop charger"
    - "searching look dn | location=in the bedroom"
    - "switching switch s | theme=the study lamp | state=off"
- id: hh-0088
  text: "if the hallway light is on leave it, if it isn't turn it on, and no matter what lock the front door"
  tasks:
    - "check_state is c | theme=the hallway light | state=on"
    - "check_state is c | theme=it->the hallway light"
    - "switching turn dn | theme=it->the hallway light | state=on@2"
    - "closing lock s | theme=the front door"
  note: "'leave it' is no task; the restatement merges"
- id: hh-0089
  text: "Bring the chairs in from the garden if it starts raining, and regardless, close the parasol."
  tasks:
    - "bringing Bring dp | theme=the chairs | source=from the garden"
    - "check_state starts c | theme=it | state=raining"
    - "closing close s | theme=the parasol"
- id: hh-0090
  text: "If the towels on the rail are dry, fold, no, put them in the cupboard, otherwise switch the towel rail on. Afterwards come back to the kitchen."
  tasks:
    - "check_state are c | theme=the towels on the rail | state=dry"
    - "placing put dp | theme=them->the towels on the rail | goal=in the cupboard"
    - "switching switch dn | theme=the towel rail | state=on"
    - "motion come s | goal=to the kitchen"
- id: hh-0091
  text: "See whether the freezer is on. If it is not, switch it on."
  tasks:
    - "check_state See c | theme=the freezer | state=on"
    - "check_state is@2 c | theme=it->the freezer"
    - "switching switch dn | theme=it->the freezer | state=on"
  note: "the restated condition merges into the check across sentences"
- id: hh-0092
  text: "Check whether the garage door is shut. If it isn't, shut it and lock it."
  tasks:
    - "check_state Check c | theme=the garage door | state=shut"
    - "check_state is@2 c | theme=it->the garage door"
    - "closing shut dn | theme=it->the garage door"
    - "closing lock dn | theme=it->the garage door"
- id: hh-0093
  text: "There may be some lemonade in the garage fridge. If there is some, bring a bottle out to the patio."
  tasks:
    - "check_state be c | theme=some lemonade | location=in the garage fridge"
    - "check_state is c"
    - "bringing bring dp | theme=a bottle | goal=to the patio"
  note: "the hedge is the condition; 'if there is some' restates it and merges"
- id: hh-0094
  text: "There might be a spare bulb in the kitchen drawer. If there isn't one, bring me the torch from the car; if there is, put it in the hall lamp."
  tasks:
    - "check_state be c | theme=a spare bulb | location=in the kitchen drawer"
    - "check_state is c | theme=one->a spare bulb"
    - "bringing bring dn | beneficiary=me | theme=the torch | source=from the car"
    - "check_state is c"
    - "placing put dp | theme=it->a spare bulb | goal=in the hall lamp"
- id: hh-0095
  text: "Look for the plasters in the bathroom cabinet. If you find them, bring them to Leo in the garden. If you don't find any, bring him the first aid box from the car."
  tasks:
    - "searching Look c | theme=the plasters | location=in the bathroom cabinet"
    - "searching find c | theme=them->the plasters"
    - "bringing bring dp | theme=them->the plasters | beneficiary=to Leo | location=in the garden"
    - "searching find c | theme=any->the plasters"
    - "bringing bring dn | beneficiary=him | theme=the first aid box | source=from the car"
  note: "both restatements merge into the first search"
- id: hh-0096
  text: "Have a look in the shed for the secateurs. If you find them there, put them on the garden table. If you don't find them, check the greenhouse."
  tasks:
    - "searching look c | location=in the shed | theme=the secateurs"
    - "searching find c | theme=them->the secateurs | location=there->in the shed"
    - "placing put dp | theme=them->the secateurs | goal=on the garden table"
    - "searching find c | theme=them->the secateurs"
    - "searching check dn | location=the greenhouse"
- id: hh-0097
  text: "Can you see if the back bedroom window is open? If it is, close it. If it's not, leave it."
  tasks:
    - "check_state see c | theme=the back bedroom window | state=open"
    - "check_state is@2 c | theme=it->the back bedroom window"
    - "closing close dp | theme=it->the back bedroom window"
    - "check_state 's c | theme=it->the back bedroom window"
  note: "'leave it' is no task"
- id: hh-0098
  text: "I think the hose might still be on in the front garden. If it is, turn it off, and if it isn't, bring it into the garage."
  tasks:
    - "check_state be c | theme=the hose | state=on | location=in the front garden"
    - "check_state is c | theme=it->the hose"
    - "switching turn dp | theme=it->the hose | state=off"
    - "check_state is c | theme=it->the hose"
    - "bringing bring dn | theme=it->the hose | goal=into the garage"
- id: hh-0099
  text: "Find out whether the baby's bottle is in the steriliser. If it is, bring it to me. If not, look on the drying rack."
  tasks:
    - "check_state Find c | theme=the baby's bottle | location=in the steriliser"
    - "check_state is@2 c | theme=it->the baby's bottle"
    - "bringing bring dp | theme=it->the baby's bottle | beneficiary=to me"
    - "searching look dn | location=on the drying rack"
  note: "'find out whether' governs a test: check_state"
- id: hh-0100
  text: "Perhaps the scissors are in the craft box. If they are, give them to Mia. If they aren't there, search her desk."
  tasks:
    - "check_state are c | theme=the scissors | location=in the craft box"
    - "check_state are c | theme=they->the scissors"
    - "bringing give dp | theme=them->the scissors | beneficiary=to Mia"
    - "check_state are c | theme=they->the scissors | location=there->in the craft box"
    - "searching search dn | location=her desk"
- id: hh-0101
  text: "Check if the paddling pool has water in it. If it does, switch the pump on. If it doesn't, bring the hose over."
  tasks:
    - "check_state Check c | theme=the paddling pool"
    - "check_state does c | theme=it->the paddling pool"
    - "switching switch dp | theme=the pump | state=on"
    - "check_state does c | theme=it->the paddling pool"
    - "bringing bring dn | theme=the hose"
  note: "'if it does' / 'if it doesn't' restate the check with the auxiliary"
- id: hh-0102
  text: "Go and see if the tumble dryer has stopped. If it has, take the clothes out and bring them to me; if it hasn't, switch the iron on."
  tasks:
    - "motion Go s"
    - "check_state see c | theme=the tumble dryer | state=stopped"
    - "check_state has@2 c | theme=it->the tumble dryer"
    - "taking take dp | theme=the clothes"
    - "bringing bring dp | theme=them->the clothes | beneficiary=to me"
    - "check_state has c | theme=it->the tumble dryer"
    - "switching switch dn | theme=the iron | state=on"
- id: hh-0103
  text: "The bird bath might be empty. If so, fill, no, just bring me the jug from the kitchen. If it isn't, leave it."
  tasks:
    - "check_state be c | theme=The bird bath | state=empty"
    - "bringing bring dp | beneficiary=me | theme=the jug | source=from the kitchen"
    - "check_state is c | theme=it->The bird bath"
- id: hh-0104
  text: "Look for my running shoes by the back door. If you spot them, bring them up to the bedroom. If you can't see them there, look in the car."
  tasks:
    - "searching Look c | theme=my running shoes | location=by the back door"
    - "searching spot c | theme=them->my running shoes"
    - "bringing bring dp | theme=them->my running shoes | goal=to the bedroom"
    - "searching see c | theme=them->my running shoes | location=there->by the back door"
    - "searching look dn | location=in the car"
- id: hh-0105
  text: "Someone left the garage light on all night. Switch it off, please."
  tasks:
    - "switching Switch s | theme=it | state=off"
  note: "narrative context: the 'left ... on' is no task"
- id: hh-0106
  text: "The kids dragged their bikes into the hallway again. Take them back out to the shed."
  tasks:
    - "bringing Take s | theme=them | goal=to the shed"
- id: hh-0107
  text: "My husband put the wet towels on the bed. Hang them over the bath, would you?"
  tasks:
    - "placing Hang s | theme=them | goal=over the bath"
- id: hh-0108
  text: "The wind blew the balcony door open. Close it and lock it."
  tasks:
    - "closing Close s | theme=it"
    - "closing lock s | theme=it"
- id: hh-0109
  text: "Grandpa switched the tv on and fell asleep. Turn it off quietly."
  tasks:
    - "switching Turn s | theme=it | state=off"
- id: hh-0110
  text: "I brought the shopping in but left it in the hall. Put the frozen stuff in the freezer."
  tasks:
    - "placing Put s | theme=the frozen stuff | goal=in the freezer"
- id: hh-0111
  text: "Tom opened all the windows in the study this morning. Shut them before it rains."
  tasks:
    - "closing Shut s | theme=them"
- id: hh-0112
  text: "The dog carried my slipper out to the garden. Could you fetch it back for me?"
  tasks:
    - "bringing fetch s | theme=it | beneficiary=for me"
- id: hh-0113
  text: "Mia took the scissors to her room and never brought them back. Bring them to the kitchen."
  tasks:
    - "bringing Bring s | theme=them | goal=to the kitchen"
- id: hh-0114
  text: "somebody turned the heating right up in the office open a window in there"
  tasks:
    - "opening open s | theme=a window | location=in there"
- id: hh-0115
  text: "The plumber switched the water heater off yesterday. Please switch it back on."
  tasks:
    - "switching switch s | theme=it | state=on"
- id: hh-0116
  text: "I dropped my earring behind the bathroom sink. Find it for me."
  tasks:
    - "searching Find s | theme=it | beneficiary=for me"
- id: hh-0117
  text: "The cat has pulled the clean washing off the line. Pick it up and put it in the basket."
  tasks:
    - "taking Pick s | theme=it"
    - "placing put s | theme=it | goal=in the basket"
- id: hh-0118
  text: "Our neighbour left a parcel on the doorstep for us. Bring it in and set it down on the hall table."
  tasks:
    - "bringing Bring s | theme=it | goal=in"
    - "placing set s | theme=it | goal=on the hall table"
- id: hh-0119
  text: "Dad locked the shed and took the key with him. Check whether the shed window is open."
  tasks:
    - "check_state Check s | theme=the shed window | state=open"
- id: hh-0120
  text: "Emma forgot to close the fridge after breakfast. Could you close it and see if the milk is still cold?"
  tasks:
    - "closing close@2 s | theme=it"
    - "check_state see s | theme=the milk | state=cold"
  note: "what Emma forgot to do is context: the first 'close' is no task"
- id: hh-0121
  text: "Bring the garden hose round to the front if it's in the shed."
  tasks:
    - "bringing Bring dp | theme=the garden hose | goal=to the front"
    - "check_state 's c | theme=it->the garden hose | location=in the shed"
  note: "the condition after its dependent"
- id: hh-0122
  text: "Switch the porch light on for the pizza guy when it gets dark."
  tasks:
    - "switching Switch dp | theme=the porch light | state=on | beneficiary=for the pizza guy"
    - "check_state gets c | theme=it | state=dark"
  note: "'when it gets dark' is a condition on the world, not only a time"
- id: hh-0123
  text: "Put the lasagne in the oven once the oven is hot."
  tasks:
    - "placing Put dp | theme=the lasagne | goal=in the oven"
    - "check_state is c | theme=the oven | state=hot"
- id: hh-0124
  text: "Hand the baby wipes to Jo, if she's in the nursery."
  tasks:
    - "bringing Hand dp | theme=the baby wipes | beneficiary=to Jo"
    - "check_state 's c | theme=she | location=in the nursery"
- id: hh-0125
  text: "close the car windows and lock the car if the keys are on the hook"
  tasks:
    - "closing close dp | theme=the car windows"
    - "closing lock dp | theme=the car"
    - "check_state are c | theme=the keys | location=on the hook"
  note: "the writer means the condition for both requests"
- id: hh-0126
  text: "Open the shed and take the mower out, then bring the rake to the lawn if it is dry."
  tasks:
    - "opening Open s | theme=the shed"
    - "taking take s | theme=the mower"
    - "bringing bring dp | theme=the rake | goal=to the lawn"
    - "check_state is c | theme=it | state=dry"
  note: "the condition covers only the last request"
- id: hh-0127
  text: "Fetch me a jumper from the wardrobe, unless the heating's on already."
  tasks:
    - "bringing Fetch dn | beneficiary=me | theme=a jumper | source=from the wardrobe"
    - "check_state 's c | theme=the heating | state=on"
- id: hh-0128
  text: "Take the sandwiches out to the shed for dad if he's still working out there."
  tasks:
    - "bringing Take dp | theme=the sandwiches | goal=to the shed | beneficiary=for dad"
    - "check_state 's c | theme=he | state=working"
- id: hh-0129
  text: "Bring my gloves from the car. Only if it's cold outside, though."
  tasks:
    - "bringing Bring dp | theme=my gloves | source=from the car"
    - "check_state 's c | theme=it | state=cold"
  note: "a condition stated in the next sentence governs the request before it"
- id: hh-0130
  text: "Put the cake in the fridge if the icing is still soft."
  tasks:
    - "placing Put dp | theme=the cake | goal=in the fridge"
    - "check_state is c | theme=the icing | state=soft"
- id: hh-0131
  text: "If the nursery is cold, switch on the heater in there, and close Ben's window if it's open."
  tasks:
    - "check_state is c | theme=the nursery | state=cold"
    - "switching switch dp | state=on | theme=the heater | location=in there->the nursery"
    - "closing close dp | theme=Ben's window"
    - "check_state 's c | theme=it->Ben's window | state=open"
  note: "two conditions, each with its own dependent: the close goes to the one after it"
- id: hh-0132
  text: "Bring in the washing if it's dry. Close the barbecue lid if it starts to rain."
  tasks:
    - "bringing Bring dp | theme=the washing"
    - "check_state 's c | theme=it->the washing | state=dry"
    - "closing Close dp | theme=the barbecue lid"
    - "check_state starts c | theme=it | state=rain"
  note: "each condition after its own dependent, one per sentence"
- id: hh-0133
  text: "Turn the fan off if the room is cool enough, and if Leo is asleep, shut his door."
  tasks:
    - "switching Turn dp | theme=the fan | state=off"
    - "check_state is c | theme=the room | state=cool"
    - "check_state is c | theme=Leo | state=asleep"
    - "closing shut dp | theme=his door"
- id: hh-0134
  text: "Take the parcel to the office if it's for Sara. Leave it on the hall table if it's for me."
  tasks:
    - "bringing Take dp | theme=the parcel | goal=to the office"
    - "check_state 's c | theme=it->the parcel | beneficiary=for Sara"
    - "placing Leave dp | theme=it->the parcel | goal=on the hall table"
    - "check_state 's c | theme=it->the parcel | beneficiary=for me"
  note: "two conditions after their dependents; they differ in beneficiary, so they do not merge"
- id: hh-0135
  text: "If the bins are full, take them out to the curb, and bring the empty one back in if the truck has been."
  tasks:
    - "check_state are c | theme=the bins | state=full"
    - "bringing take dp | theme=them->the bins | goal=to the curb"
    - "bringing bring dp | theme=the empty one | goal=in"
    - "check_state been c | theme=the truck"
- id: hh-0136
  text: "Open the greenhouse if it's hot. And water, no, switch the sprinkler on if the soil is dry."
  tasks:
    - "opening Open dp | theme=the greenhouse"
    - "check_state 's c | theme=it | state=hot"
    - "switching switch dp | theme=the sprinkler | state=on"
    - "check_state is c | theme=the soil | state=dry"
- id: hh-0137
  text: "robot open the loft hatch and if it wont open bring me the hook pole from the garage"
  tasks:
    - "opening open c | theme=the loft hatch"
    - "bringing bring dn | beneficiary=me | theme=the hook pole | source=from the garage"
  note: "typed 'wont' without the apostrophe: still a bare failure clause"
- id: hh-0138
  text: "Switch the electric blanket on in our bed. Should that not work, put a hot water bottle in it."
  tasks:
    - "switching Switch c | theme=the electric blanket | state=on | location=in our bed"
    - "placing put dn | theme=a hot water bottle | goal=in it->in our bed"
- id: hh-0139
  text: "Close the car boot, and if the lid won't shut, put the bags on the back seat."
  tasks:
    - "closing Close c | theme=the car boot"
    - "placing put dn | theme=the bags | goal=on the back seat"
  note: "'if the lid won't shut' is the close's own failure: no task of its own"
- id: hh-0140
  text: "Get the deckchairs from the garage. If you can't manage, just bring one."
  tasks:
    - "bringing Get c | theme=the deckchairs | source=from the garage"
    - "bringing bring dn | theme=one->the deckchairs"
- id: hh-0141
  text: "Pour, um, no, put the cat's food in her bowl. If the bowl is dirty, put it on a saucer instead."
  tasks:
    - "placing put dn | theme=the cat's food | goal=in her bowl"
    - "check_state is c | theme=the bowl | state=dirty"
    - "placing put dp | theme=it->the cat's food | goal=on a saucer"
- id: hh-0142
  text: "Take the recycling to the garage. Actually, if the crate by the door is empty, just put it in there instead."
  tasks:
    - "bringing Take dn | theme=the recycling | goal=to the garage"
    - "check_state is c | theme=the crate by the door | state=empty"
    - "placing put dp | theme=it->the recycling | goal=in there"
- id: hh-0143
  text: "Please bring the cot mattress down from the loft, but if the loft light is broken, bring me the torch rather."
  tasks:
    - "bringing bring dn | theme=the cot mattress | source=from the loft"
    - "check_state is c | theme=the loft light | state=broken"
    - "bringing bring dp | beneficiary=me | theme=the torch"
  note: "'rather' marks a replacement like 'instead'"
- id: hh-0144
  text: "Check the sandpit for toys. If there are any, put them in the toy bucket; if there aren't any, close the sandpit lid. Either way, come back to the patio."
  tasks:
    - "check_state Check c | location=the sandpit | theme=toys"
    - "check_state are c | theme=any->toys"
    - "placing put dp | theme=them->toys | goal=in the toy bucket"
    - "check_state are c | theme=any->toys"
    - "closing close dn | theme=the sandpit lid"
    - "motion come s | goal=to the patio"
  note: "'check X for Y' is here a test of presence, so the restatements with 'there are' merge"
- id: hh-0145
  text: "Is the front door locked? If it isn't, lock it. If it is, just check the back door. Whatever happens, switch the porch light on afterwards."
  tasks:
    - "check_state Is c | theme=the front door | state=locked"
    - "check_state is c | theme=it->the front door"
    - "closing lock dn | theme=it->the front door"
    - "check_state is c | theme=it->the front door"
    - "check_state check dp | theme=the back door"
    - "switching switch s | theme=the porch light | state=on"
- id: hh-0146
  text: "The window cleaner left his ladder against the house. Take it round to the side gate if it isn't too heavy."
  tasks:
    - "bringing Take dn | theme=it | goal=to the side gate"
    - "check_state is c | theme=it | state=heavy"
  note: "narrative context, then a condition after its dependent"
- id: hh-0147
  text: "Someone spilled juice in the car. Bring me the car mats from it, and if the mats are sticky, put them in the garden instead."
  tasks:
    - "bringing Bring dn | beneficiary=me | theme=the car mats | source=from it"
    - "check_state are c | theme=the mats | state=sticky"
    - "placing put dp | theme=them->the mats | goal=in the garden"
- id: hh-0148
  text: "I left the ironing board up in the spare room. Fold it, no, just put it back behind the door; if the iron is still on, turn it off."
  tasks:
    - "placing put s | theme=it | goal=behind the door"
    - "check_state is c | theme=the iron | state=on"
    - "switching turn dp | theme=it->the iron | state=off"
  note: "'and put it back' is no coordination with the later condition's task: ';' starts a new clause"
- id: hh-0149
  text: "try to plug the lamp in by the sofa if that doesnt work just move the lamp to the other socket"
  tasks:
    - "switching plug c | theme=the lamp | location=by the sofa"
    - "placing move dn | theme=the lamp | goal=to the other socket"
- id: hh-0150
  text: "Maybe the porch light is still on. If it is, switch it off. If it isn't, don't bother. In any case, lock the front door."
  tasks:
    - "check_state is c | theme=the porch light | state=on"
    - "check_state is c | theme=it->the porch light"
    - "switching switch dp | theme=it->the porch light | state=off"
    - "check_state is c | theme=it->the porch light"
    - "closing lock s | theme=the front door"
  note: "'don't bother' is no task; both restatements merge"
