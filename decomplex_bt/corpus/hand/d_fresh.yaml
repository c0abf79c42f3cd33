# Hand-written corpus D, fresh: instructions written to test the models on
# unseen wording (an honest held-out measurement). Written without looking at
# the other hand files' sentences; do not paraphrase these into training data.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: hd-0001
  text: "bring me a glass of water please"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a glass of water"
- id: hd-0002
  text: "Could you switch off the hallway light?"
  tasks:
    - "switching switch s | state=off | theme=the hallway light"
- id: hd-0003
  text: "uh go to the kitchen"
  tasks:
    - "motion go s | goal=to the kitchen"
- id: hd-0004
  text: "Please open the bedroom window, it's stuffy in here."
  tasks:
    - "opening open s | theme=the bedroom window"
  note: "context clause after the request"
- id: hd-0005
  text: "Find my reading glasses."
  tasks:
    - "searching Find s | theme=my reading glasses"
- id: hd-0006
  text: "pick up the socks off the floor"
  tasks:
    - "taking pick s | theme=the socks | source=off the floor"
- id: hd-0007
  text: "Put the dirty plates in the dishwasher."
  tasks:
    - "placing Put s | theme=the dirty plates | goal=in the dishwasher"
- id: hd-0008
  text: "Is the back door locked?"
  tasks:
    - "check_state Is s | theme=the back door | state=locked"
- id: hd-0009
  text: "Hey robot, turn the space heater on."
  tasks:
    - "switching turn s | theme=the space heater | state=on"
- id: hd-0010
  text: "Would you mind fetching Grandpa his slippers?"
  tasks:
    - "bringing fetching s | beneficiary=Grandpa | theme=his slippers"
- id: hd-0011
  text: "Take the laundry basket to the utility room."
  tasks:
    - "bringing Take s | theme=the laundry basket | goal=to the utility room"
- id: hd-0012
  text: "Can you look for the cat's brush in the bathroom cabinet?"
  tasks:
    - "searching look s | theme=the cat's brush | location=in the bathroom cabinet"
- id: hd-0013
  text: "close the fridge, someone left it open again"
  tasks:
    - "closing close s | theme=the fridge"
  note: "context clause with 'left ... open' is no task"
- id: hd-0014
  text: "Come here for a second."
  tasks:
    - "motion Come s | goal=here"
- id: hd-0015
  text: "Um, could you, uh, start the washing machine?"
  tasks:
    - "switching start s | theme=the washing machine"
- id: hd-0016
  text: "I'd like you to check whether the stove is off."
  tasks:
    - "check_state check s | theme=the stove | state=off"
- id: hd-0017
  text: "Head upstairs and open the bathroom door."
  tasks:
    - "motion Head s | direction=upstairs"
    - "opening open s | theme=the bathroom door"
- id: hd-0018
  text: "Go to the living room, pick up the empty mugs and take them to the sink."
  tasks:
    - "motion Go s | goal=to the living room"
    - "taking pick s | theme=the empty mugs"
    - "bringing take s | theme=them->the empty mugs | goal=to the sink"
- id: hd-0019
  text: "If the porch light is on, switch it off."
  tasks:
    - "check_state is c | theme=the porch light | state=on"
    - "switching switch dp | theme=it->the porch light | state=off"
- id: hd-0020
  text: "please bring me my phone if it's on the charger"
  tasks:
    - "bringing bring dp | beneficiary=me | theme=my phone"
    - "check_state 's c | theme=it->my phone | location=on the charger"
- id: hd-0021
  text: "In case the kitchen window is open, close it."
  tasks:
    - "check_state is c | theme=the kitchen window | state=open"
    - "closing close dp | theme=it->the kitchen window"
- id: hd-0022
  text: "Find Maya's backpack and bring it to her. If you can't find it, check the car."
  tasks:
    - "searching Find c | theme=Maya's backpack"
    - "bringing bring dp | theme=it->Maya's backpack | beneficiary=to her"
    - "searching find c | theme=it->Maya's backpack"
    - "searching check dn | location=the car"
- id: hd-0023
  text: "Turn on the porch light unless it's already on."
  tasks:
    - "switching Turn dn | state=on | theme=the porch light"
    - "check_state 's c | theme=it->the porch light | state=on"
- id: hd-0024
  text: "The basement lights might still be on. If so, switch them off."
  tasks:
    - "check_state be c | theme=The basement lights | state=on"
    - "switching switch dp | theme=them->The basement lights | state=off"
- id: hd-0025
  text: "i think the iron is still on, turn it off if it is"
  tasks:
    - "check_state is c | theme=the iron | state=on"
    - "switching turn dp | theme=it->the iron | state=off"
    - "check_state is c | theme=it->the iron"
- id: hd-0026
  text: "If you find my wallet, bring it to me, otherwise just come back."
  tasks:
    - "searching find c | theme=my wallet"
    - "bringing bring dp | theme=it->my wallet | beneficiary=to me"
    - "motion come dn"
- id: hd-0027
  text: "Could you see if there's any milk in the fridge and bring it to me if there is?"
  tasks:
    - "check_state see c | theme=any milk | location=in the fridge"
    - "bringing bring dp | theme=it->any milk | beneficiary=to me"
    - "check_state is c"
- id: hd-0028
  text: "Check if the front door is open. If it is, close it. If it isn't, open the window instead."
  tasks:
    - "check_state Check c | theme=the front door | state=open"
    - "check_state is@2 c | theme=it->the front door"
    - "closing close dp | theme=it->the front door"
    - "check_state is c | theme=it->the front door"
    - "opening open dn | theme=the window"
- id: hd-0029
  text: "Unless Dad is asleep, turn on the den TV."
  tasks:
    - "check_state is c | theme=Dad | state=asleep"
    - "switching turn dn | state=on | theme=the den TV"
- id: hd-0030
  text: "As long as the baby is awake, you can turn the radio on."
  tasks:
    - "check_state is c | theme=the baby | state=awake"
    - "switching turn dp | theme=the radio | state=on"
- id: hd-0031
  text: "Provided the dishwasher is finished, take the clean glasses and put them in the cupboard."
  tasks:
    - "check_state is c | theme=the dishwasher | state=finished"
    - "taking take dp | theme=the clean glasses"
    - "placing put dp | theme=them->the clean glasses | goal=in the cupboard"
- id: hd-0032
  text: "my keys should be on the hook by the door, bring them over"
  tasks:
    - "check_state be c | theme=my keys | location=on the hook by the door"
    - "bringing bring dp | theme=them->my keys"
- id: hd-0033
  text: "Go to Sam's room and see whether his window is closed; if it's open, shut it."
  tasks:
    - "motion Go s | goal=to Sam's room"
    - "check_state see s | theme=his window | state=closed"
    - "check_state 's c | theme=it->his window | state=open"
    - "closing shut dp | theme=it->his window"
  note: "the restated test has the contrary state, so it does not merge"
- id: hd-0034
  text: "If the baby monitor is off, turn it on and put it on the nightstand."
  tasks:
    - "check_state is c | theme=the baby monitor | state=off"
    - "switching turn dp | theme=it->the baby monitor | state=on"
    - "placing put dp | theme=it->the baby monitor | goal=on the nightstand"
- id: hd-0035
  text: "Look for the TV remote under the couch cushions. If you find it, give it to Leo; if you don't, check the kitchen counter."
  tasks:
    - "searching Look c | theme=the TV remote | location=under the couch cushions"
    - "searching find c | theme=it->the TV remote"
    - "bringing give dp | theme=it->the TV remote | beneficiary=to Leo"
    - "searching check dn | location=the kitchen counter"
- id: hd-0036
  text: "so um first go to the bedroom, then uh grab my charger off the desk and bring it here"
  tasks:
    - "motion go s | goal=to the bedroom"
    - "taking grab s | theme=my charger | source=off the desk"
    - "bringing bring s | theme=it->my charger | goal=here"
- id: hd-0037
  text: "Take the trash bag out to the bins."
  tasks:
    - "bringing Take s | theme=the trash bag | goal=to the bins"
- id: hd-0038
  text: "Could you put the milk back in the fridge, please?"
  tasks:
    - "placing put s | theme=the milk | goal=in the fridge"
- id: hd-0039
  text: "put the kettle on"
  tasks:
    - "switching put s | theme=the kettle | state=on"
  note: "'put the kettle on' means switch it on"
- id: hd-0040
  text: "go to the kitchen no sorry to the dining room"
  tasks:
    - "motion go s | goal=to the dining room"
  note: "self-correction: the corrected goal counts"
- id: hd-0041
  text: "Switch off the tv and then close the curtains."
  tasks:
    - "switching Switch s | state=off | theme=the tv"
    - "closing close s | theme=the curtains"
- id: hd-0042
  text: "Deliver this parcel to Mrs Patel."
  tasks:
    - "bringing Deliver s | theme=this parcel | beneficiary=to Mrs Patel"
- id: hd-0043
  text: "Could you locate my car keys? I need them in five minutes."
  tasks:
    - "searching locate s | theme=my car keys"
- id: hd-0044
  text: "Power up my laptop."
  tasks:
    - "switching Power s | state=up | theme=my laptop"
- id: hd-0045
  text: "Stop the dishwasher, it's making a weird noise."
  tasks:
    - "switching Stop s | theme=the dishwasher"
- id: hd-0046
  text: "is the garage door still open? if it is close it"
  tasks:
    - "check_state is c | theme=the garage door | state=open"
    - "check_state is c | theme=it->the garage door"
    - "closing close dp | theme=it->the garage door"
- id: hd-0047
  text: "Tell me if the window in the bathroom is open."
  tasks:
    - "check_state is s | theme=the window in the bathroom | state=open"
  note: "an embedded question is a state test with no dependents"
- id: hd-0048
  text: "My phone's probably in the car. Can you go get it?"
  tasks:
    - "check_state 's c | theme=My phone | location=in the car"
    - "motion go dp"
    - "bringing get dp | theme=it->My phone"
- id: hd-0049
  text: "If Anna is in the kitchen, give her this note; otherwise leave it on her desk."
  tasks:
    - "check_state is c | theme=Anna | location=in the kitchen"
    - "bringing give dp | beneficiary=her | theme=this note"
    - "placing leave dn | theme=it->this note | goal=on her desk"
- id: hd-0050
  text: "bring the laptop to my office unless it's charging"
  tasks:
    - "bringing bring dn | theme=the laptop | goal=to my office"
    - "check_state 's c | theme=it->the laptop | state=charging"
- id: hd-0051
  text: "Could you please go upstairs and check if the kids' bedroom light is on? If it is, switch it off, and if not, just come back down."
  tasks:
    - "motion go s | direction=upstairs"
    - "check_state check c | theme=the kids' bedroom light | state=on"
    - "check_state is@2 c | theme=it->the kids' bedroom light"
    - "switching switch dp | theme=it->the kids' bedroom light | state=off"
    - "motion come dn | direction=down"
- id: hd-0052
  text: "Is there any coffee left? If there is, bring me a cup."
  tasks:
    - "check_state Is c | theme=any coffee"
    - "check_state is c"
    - "bringing bring dp | beneficiary=me | theme=a cup"
- id: hd-0053
  text: "Find the scissors and put them back in the drawer."
  tasks:
    - "searching Find s | theme=the scissors"
    - "placing put s | theme=them->the scissors | goal=in the drawer"
- id: hd-0054
  text: "hey can u take the chicken out of the freezer and leave it on the counter to thaw"
  tasks:
    - "taking take s | theme=the chicken | source=out of the freezer"
    - "placing leave s | theme=it->the chicken | goal=on the counter"
- id: hd-0055
  text: "The front door might be unlocked. If it is, close it."
  tasks:
    - "check_state be c | theme=The front door | state=unlocked"
    - "check_state is c | theme=it->The front door"
    - "closing close dp | theme=it->The front door"
- id: hd-0056
  text: "I left my book in the garden. Could you fetch it?"
  tasks:
    - "bringing fetch s | theme=it"
  note: "context sentence with 'left' carries no task"
- id: hd-0057
  text: "In case you can't find the blue mug, just bring me any clean cup."
  tasks:
    - "searching find c | theme=the blue mug"
    - "bringing bring dn | beneficiary=me | theme=any clean cup"
- id: hd-0058
  text: "When you find Jake's football, put it in the garage."
  tasks:
    - "searching find c | theme=Jake's football"
    - "placing put dp | theme=it->Jake's football | goal=in the garage"
- id: hd-0059
  text: "please please turn the music off, I'm trying to sleep"
  tasks:
    - "switching turn s | theme=the music | state=off"
- id: hd-0060
  text: "Go into the kitchen, open the fridge, grab a yogurt, close the fridge and bring the yogurt to me."
  tasks:
    - "motion Go s | goal=into the kitchen"
    - "opening open s | theme=the fridge"
    - "taking grab s | theme=a yogurt"
    - "closing close s | theme=the fridge"
    - "bringing bring s | theme=the yogurt | beneficiary=to me"
- id: hd-0061
  text: "Could you check the pantry for pasta?"
  tasks:
    - "searching check s | location=the pantry | theme=pasta"
- id: hd-0062
  text: "If the towels in the dryer are dry, take them out and put them on the bed."
  tasks:
    - "check_state are c | theme=the towels in the dryer | state=dry"
    - "taking take dp | theme=them->the towels in the dryer"
    - "placing put dp | theme=them->the towels in the dryer | goal=on the bed"
- id: hd-0063
  text: "Turn on the study lamp if it's off."
  tasks:
    - "switching Turn dp | state=on | theme=the study lamp"
    - "check_state 's c | theme=it->the study lamp | state=off"
- id: hd-0064
  text: "Before you do anything else, close the back door."
  tasks:
    - "closing close s | theme=the back door"
- id: hd-0065
  text: "After you've put the groceries away, switch the kettle on."
  tasks:
    - "placing put s | theme=the groceries"
    - "switching switch s | theme=the kettle | state=on"
- id: hd-0066
  text: "Bring Grandma her glasses. They should be on the windowsill."
  tasks:
    - "bringing Bring dp | beneficiary=Grandma | theme=her glasses"
    - "check_state be c | theme=They->her glasses | location=on the windowsill"
  note: "hedged statement after the request"
- id: hd-0067
  text: "The remote is on the armchair. Give it to Tom."
  tasks:
    - "bringing Give s | theme=it | beneficiary=to Tom"
  note: "a plain statement only gives context"
- id: hd-0068
  text: "could you like go check if the garage is locked or whatever"
  tasks:
    - "motion go s"
    - "check_state check s | theme=the garage | state=locked"
- id: hd-0069
  text: "Take my coat off the chair and put it in the closet."
  tasks:
    - "taking Take s | theme=my coat | source=off the chair"
    - "placing put s | theme=it->my coat | goal=in the closet"
- id: hd-0070
  text: "If the mail is on the doormat, pick it up and bring it to the kitchen table."
  tasks:
    - "check_state is c | theme=the mail | location=on the doormat"
    - "taking pick dp | theme=it->the mail"
    - "bringing bring dp | theme=it->the mail | goal=to the kitchen table"
- id: hd-0071
  text: "Search the garage for the flashlight. If it's not there, look in the shed."
  tasks:
    - "searching Search s | location=the garage | theme=the flashlight"
    - "check_state 's c | theme=it->the flashlight | location=there->the garage"
    - "searching look dn | location=in the shed"
- id: hd-0072
  text: "Turn left at the end of the hall and stop by the bathroom door."
  tasks:
    - "motion Turn s | direction=left | location=at the end of the hall"
    - "motion stop s | goal=by the bathroom door"
- id: hd-0073
  text: "Bring the baby's bottle to the nursery, and if the nursery door is closed, open it first."
  tasks:
    - "bringing Bring s | theme=the baby's bottle | goal=to the nursery"
    - "check_state is c | theme=the nursery door | state=closed"
    - "opening open dp | theme=it->the nursery door"
- id: hd-0074
  text: "Grab a beer from the fridge for me, would ya"
  tasks:
    - "bringing Grab s | theme=a beer | source=from the fridge | beneficiary=for me"
- id: hd-0075
  text: "Could you get the mop out of the closet?"
  tasks:
    - "taking get s | theme=the mop | source=out of the closet"
- id: hd-0076
  text: "Go to the front door and see if the package is on the porch; if it is, bring it inside."
  tasks:
    - "motion Go s | goal=to the front door"
    - "check_state see c | theme=the package | location=on the porch"
    - "check_state is@2 c | theme=it->the package"
    - "bringing bring dp | theme=it->the package | goal=inside"
- id: hd-0077
  text: "if you cant find the charger just bring me the laptop"
  tasks:
    - "searching find c | theme=the charger"
    - "bringing bring dn | beneficiary=me | theme=the laptop"
- id: hd-0078
  text: "Put the flowers on the dining table and then open the curtains so they get some sun."
  tasks:
    - "placing Put s | theme=the flowers | goal=on the dining table"
    - "opening open s | theme=the curtains"
- id: hd-0079
  text: "Please fetch my slippers from the bedroom. I think they're under the bed."
  tasks:
    - "bringing fetch dp | theme=my slippers | source=from the bedroom"
    - "check_state 're c | theme=they->my slippers | location=under the bed"
- id: hd-0080
  text: "Switch the bathroom fan on, then come back to the living room."
  tasks:
    - "switching Switch s | theme=the bathroom fan | state=on"
    - "motion come s | goal=to the living room"
- id: hd-0081
  text: "Can you see if Emma's door is open?"
  tasks:
    - "check_state see s | theme=Emma's door | state=open"
- id: hd-0082
  text: "I'm cold. Close the window in the bedroom, would you?"
  tasks:
    - "closing Close s | theme=the window | location=in the bedroom"
- id: hd-0083
  text: "Turn off the stove if the soup is boiling."
  tasks:
    - "switching Turn dp | state=off | theme=the stove"
    - "check_state is c | theme=the soup | state=boiling"
- id: hd-0084
  text: "take the plates off the table, put them in the sink and, uh, switch the dishwasher on"
  tasks:
    - "taking take s | theme=the plates | source=off the table"
    - "placing put s | theme=them->the plates | goal=in the sink"
    - "switching switch s | theme=the dishwasher | state=on"
- id: hd-0085
  text: "The bedroom window could be open. If it is, close it; if it isn't, turn the fan on."
  tasks:
    - "check_state be c | theme=The bedroom window | state=open"
    - "check_state is c | theme=it->The bedroom window"
    - "closing close dp | theme=it->The bedroom window"
    - "check_state is c | theme=it->The bedroom window"
    - "switching turn dn | theme=the fan | state=on"
- id: hd-0086
  text: "Could you bring me the newspaper from the porch and then go to the kitchen"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the newspaper | source=from the porch"
    - "motion go s | goal=to the kitchen"
- id: hd-0087
  text: "if the washing machine is done, take the clothes out and put them in the dryer, then turn the dryer on"
  tasks:
    - "check_state is c | theme=the washing machine | state=done"
    - "taking take dp | theme=the clothes"
    - "placing put dp | theme=them->the clothes | goal=in the dryer"
    - "switching turn dp | theme=the dryer | state=on"
- id: hd-0088
  text: "Go find Ben and give him his phone."
  tasks:
    - "motion Go s"
    - "searching find s | theme=Ben"
    - "bringing give s | beneficiary=him | theme=his phone"
- id: hd-0089
  text: "Is my jacket in the hall closet? If not, check the car."
  tasks:
    - "check_state Is c | theme=my jacket | location=in the hall closet"
    - "searching check dn | location=the car"
- id: hd-0090
  text: "Walk over to the window and close the curtains."
  tasks:
    - "motion Walk s | goal=to the window"
    - "closing close s | theme=the curtains"
- id: hd-0091
  text: "Don't forget to switch off the coffee machine."
  tasks:
    - "switching switch s | state=off | theme=the coffee machine"
- id: hd-0092
  text: "If Lisa is in her room, give her the keys, if she isn't, put them on the hook."
  tasks:
    - "check_state is c | theme=Lisa | location=in her room"
    - "bringing give dp | beneficiary=her | theme=the keys"
    - "check_state is c | theme=she->Lisa"
    - "placing put dn | theme=them->the keys | goal=on the hook"
- id: hd-0093
  text: "I need my medicine. It's in the bathroom cabinet, top shelf. Bring it please."
  tasks:
    - "bringing Bring s | theme=it"
  note: "two context sentences, then the request"
- id: hd-0094
  text: "open the garage door, no sorry, close the garage door"
  tasks:
    - "closing close s | theme=the garage door"
  note: "self-correction: the retracted request is no task"
- id: hd-0095
  text: "Get me a towel from the bathroom if there are any clean ones."
  tasks:
    - "bringing Get dp | beneficiary=me | theme=a towel | source=from the bathroom"
    - "check_state are c | theme=any clean ones"
- id: hd-0096
  text: "The cat food is in the pantry I believe, bring the bag to the kitchen"
  tasks:
    - "check_state is c | theme=The cat food | location=in the pantry"
    - "bringing bring dp | theme=the bag | goal=to the kitchen"
  note: "hedge stated after the fact ('I believe')"
- id: hd-0097
  text: "Go to the garden and, if the hose is on, turn it off."
  tasks:
    - "motion Go s | goal=to the garden"
    - "check_state is c | theme=the hose | state=on"
    - "switching turn dp | theme=it->the hose | state=off"
- id: hd-0098
  text: "Would you be so kind as to bring Mr Jones a cup of tea?"
  tasks:
    - "bringing bring s | beneficiary=Mr Jones | theme=a cup of tea"
- id: hd-0099
  text: "turn on the tv and bring me the remote"
  tasks:
    - "switching turn s | state=on | theme=the tv"
    - "bringing bring s | beneficiary=me | theme=the remote"
- id: hd-0100
  text: "If the milk is out on the counter, put it back in the fridge; if it isn't, forget it."
  tasks:
    - "check_state is c | theme=the milk | location=on the counter"
    - "placing put dp | theme=it->the milk | goal=in the fridge"
    - "check_state is c | theme=it->the milk"
- id: hd-0101
  text: "Check the mailbox for letters, and if there are any, bring them to me."
  tasks:
    - "searching Check s | location=the mailbox | theme=letters"
    - "check_state are c | theme=any->letters"
    - "bringing bring dp | theme=them->letters | beneficiary=to me"
- id: hd-0102
  text: "Open the dishwasher, take out the clean cups and put them on the shelf above the sink."
  tasks:
    - "opening Open s | theme=the dishwasher"
    - "taking take s | theme=the clean cups"
    - "placing put s | theme=them->the clean cups | goal=on the shelf above the sink"
- id: hd-0103
  text: "um so the thing is the heater's been on all day, could you turn it off"
  tasks:
    - "switching turn s | theme=it | state=off"
  note: "context statement, then the request"
- id: hd-0104
  text: "Search the bedroom for my earrings. If you find them, put them in the jewelry box."
  tasks:
    - "searching Search c | location=the bedroom | theme=my earrings"
    - "searching find c | theme=them->my earrings"
    - "placing put dp | theme=them->my earrings | goal=in the jewelry box"
- id: hd-0105
  text: "in case the front door is unlocked, close it and come to me"
  tasks:
    - "check_state is c | theme=the front door | state=unlocked"
    - "closing close dp | theme=it->the front door"
    - "motion come dp | goal=to me"
- id: hd-0106
  text: "Could you bring the vacuum cleaner from the hall closet into the living room and switch it on?"
  tasks:
    - "bringing bring s | theme=the vacuum cleaner | source=from the hall closet | goal=into the living room"
    - "switching switch s | theme=it->the vacuum cleaner | state=on"
- id: hd-0107
  text: "Unless the rice is already cooked, turn on the rice cooker."
  tasks:
    - "check_state is c | theme=the rice | state=cooked"
    - "switching turn dn | state=on | theme=the rice cooker"
- id: hd-0108
  text: "Give the dog his ball, it's under the sofa."
  tasks:
    - "bringing Give s | beneficiary=the dog | theme=his ball"
  note: "a plain statement only gives context"
- id: hd-0109
  text: "Pick the toys up and put them in the box in the corner."
  tasks:
    - "taking Pick s | theme=the toys"
    - "placing put s | theme=them->the toys | goal=in the box in the corner"
- id: hd-0110
  text: "If my coffee is cold, take it back to the kitchen."
  tasks:
    - "check_state is c | theme=my coffee | state=cold"
    - "bringing take dp | theme=it->my coffee | goal=to the kitchen"
- id: hd-0111
  text: "Go to the bathroom and look for the hairdryer, and when you find it bring it to Sophie in the bedroom."
  tasks:
    - "motion Go s | goal=to the bathroom"
    - "searching look c | theme=the hairdryer"
    - "searching find c | theme=it->the hairdryer"
    - "bringing bring dp | theme=it->the hairdryer | beneficiary=to Sophie | goal=in the bedroom"
- id: hd-0112
  text: "Okay robot, three things: close the back door, turn off the kitchen lights, and then come back here."
  tasks:
    - "closing close s | theme=the back door"
    - "switching turn s | state=off | theme=the kitchen lights"
    - "motion come s | goal=here"
- id: hd-0113
  text: "Bring me the milk if there's some in the fridge, or else get me some juice."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the milk"
    - "check_state 's c | theme=some->the milk | location=in the fridge"
    - "bringing get dn | beneficiary=me | theme=some juice"
- id: hd-0114
  text: "Open the balcony door, and if that doesn't work, open the kitchen window instead."
  tasks:
    - "opening Open c | theme=the balcony door"
    - "opening open dn | theme=the kitchen window"
- id: hd-0115
  text: "Should you find my earbuds, leave them on my desk."
  tasks:
    - "searching find c | theme=my earbuds"
    - "placing leave dp | theme=them->my earbuds | goal=on my desk"
- id: hd-0116
  text: "ok so uh when you get a sec go to the kitchen check if the dishwasher is done and if it is open it take out the plates and put them in the cupboard"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "check_state check c | theme=the dishwasher | state=done"
    - "check_state is@2 c | theme=it->the dishwasher"
    - "opening open dp | theme=it->the dishwasher"
    - "taking take dp | theme=the plates"
    - "placing put dp | theme=them->the plates | goal=in the cupboard"
  note: "speech-like run-on, no punctuation"
- id: hd-0117
  text: "Could you take Noah's lunchbox to his room, then turn off the hallway light, and if the front door is open, close it, and after that come back to me?"
  tasks:
    - "bringing take s | theme=Noah's lunchbox | goal=to his room"
    - "switching turn s | state=off | theme=the hallway light"
    - "check_state is c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
    - "motion come s | goal=to me"
- id: hd-0118
  text: "I think there's a spare battery in the junk drawer. Grab one for me, and if there isn't one, check the garage."
  tasks:
    - "check_state 's c | theme=a spare battery | location=in the junk drawer"
    - "bringing Grab dp | theme=one->a spare battery | beneficiary=for me"
    - "check_state is c | theme=one->a spare battery"
    - "searching check dn | location=the garage"
- id: hd-0119
  text: "Hey, um, the living room's a mess. Pick up the newspapers, put them in the recycling bin, and uh, open a window, it smells in there."
  tasks:
    - "taking Pick s | theme=the newspapers"
    - "placing put s | theme=them->the newspapers | goal=in the recycling bin"
    - "opening open s | theme=a window"
- id: hd-0120
  text: "can you go to the bedroom and if the bed lamp is on switch it off and if it isn't then just close the door"
  tasks:
    - "motion go s | goal=to the bedroom"
    - "check_state is c | theme=the bed lamp | state=on"
    - "switching switch dp | theme=it->the bed lamp | state=off"
    - "check_state is c | theme=it->the bed lamp"
    - "closing close dn | theme=the door"
