# Hand-written corpus D, coverage: new instructions for the constructions the
# models got wrong on d_fresh.yaml (take/get/grab as bringing vs taking, 'put X
# on' and 'stop by', participle and adjective states, plain context statements
# vs hedges, 'check X for Y', double objects with named people, 'in case',
# 'before/after/once', 'should you', sentence-initial 'unless', sequential
# tasks around a conditional, lone checks after 'go', self-corrections).
# New sentences, not paraphrases of d_fresh (which stays a fair measurement).
# Ids are hcv-* because c_speech.yaml already uses hc-0001..hc-0115.
# Markup: see decomplex_bt/corpus/markup.py and docs/interpretation.md.
- id: hcv-0001
  text: "Take these towels to the bathroom upstairs."
  tasks:
    - "bringing Take s | theme=these towels | goal=to the bathroom upstairs"
- id: hcv-0002
  text: "take the empty bottles out to the recycling"
  tasks:
    - "bringing take s | theme=the empty bottles | goal=to the recycling"
- id: hcv-0003
  text: "Could you take this plate back to the kitchen for me?"
  tasks:
    - "bringing take s | theme=this plate | goal=to the kitchen | beneficiary=for me"
- id: hcv-0004
  text: "Take the dog's leash to the front door."
  tasks:
    - "bringing Take s | theme=the dog's leash | goal=to the front door"
- id: hcv-0005
  text: "take grandpa's pills up to his room"
  tasks:
    - "bringing take s | theme=grandpa's pills | goal=to his room"
- id: hcv-0006
  text: "Please take the shopping bags into the kitchen."
  tasks:
    - "bringing take s | theme=the shopping bags | goal=into the kitchen"
- id: hcv-0007
  text: "Take the wet umbrella off the hook."
  tasks:
    - "taking Take s | theme=the wet umbrella | source=off the hook"
- id: hcv-0008
  text: "take a cookie from the jar"
  tasks:
    - "taking take s | theme=a cookie | source=from the jar"
- id: hcv-0009
  text: "grab the tape measure from the toolbox and put it on the workbench"
  tasks:
    - "taking grab s | theme=the tape measure | source=from the toolbox"
    - "placing put s | theme=it->the tape measure | goal=on the workbench"
- id: hcv-0010
  text: "Grab the ketchup and bring it to the table."
  tasks:
    - "taking Grab s | theme=the ketchup"
    - "bringing bring s | theme=it->the ketchup | goal=to the table"
- id: hcv-0011
  text: "Get the vacuum out of the cupboard under the stairs."
  tasks:
    - "taking Get s | theme=the vacuum | source=out of the cupboard under the stairs"
- id: hcv-0012
  text: "could you get the cereal box down from the top shelf"
  tasks:
    - "taking get s | theme=the cereal box | source=from the top shelf"
- id: hcv-0013
  text: "Go get the newspaper, would you?"
  tasks:
    - "motion Go s"
    - "bringing get s | theme=the newspaper"
- id: hcv-0014
  text: "Get Oliver his water bottle."
  tasks:
    - "bringing Get s | beneficiary=Oliver | theme=his water bottle"
- id: hcv-0015
  text: "Carry the firewood to the fireplace."
  tasks:
    - "bringing Carry s | theme=the firewood | goal=to the fireplace"
- id: hcv-0016
  text: "Bring the ladder from the garage into the hallway."
  tasks:
    - "bringing Bring s | theme=the ladder | source=from the garage | goal=into the hallway"
- id: hcv-0017
  text: "pick up the baby's rattle and hand it to her"
  tasks:
    - "taking pick s | theme=the baby's rattle"
    - "bringing hand s | theme=it->the baby's rattle | beneficiary=to her"
- id: hcv-0018
  text: "Take Mia's cardigan to her, she's in the garden."
  tasks:
    - "bringing Take s | theme=Mia's cardigan | beneficiary=to her"
  note: "plain statement after the request is context"
- id: hcv-0019
  text: "Grab a spoon for me from the drawer."
  tasks:
    - "bringing Grab s | theme=a spoon | beneficiary=for me | source=from the drawer"
- id: hcv-0020
  text: "Grab the broom."
  tasks:
    - "taking Grab s | theme=the broom"
- id: hcv-0021
  text: "get the laundry out of the washer and take it to the dryer"
  tasks:
    - "taking get s | theme=the laundry | source=out of the washer"
    - "bringing take s | theme=it->the laundry | goal=to the dryer"
- id: hcv-0022
  text: "Take the remote from Jack and give it to me."
  tasks:
    - "taking Take s | theme=the remote | source=from Jack"
    - "bringing give s | theme=it->the remote | beneficiary=to me"
- id: hcv-0023
  text: "If the soup bowl is empty, take it back to the sink."
  tasks:
    - "check_state is c | theme=the soup bowl | state=empty"
    - "bringing take dp | theme=it->the soup bowl | goal=to the sink"
- id: hcv-0024
  text: "put the telly on for the kids"
  tasks:
    - "switching put s | theme=the telly | state=on | beneficiary=for the kids"
  note: "'put X on' for an appliance is switching"
- id: hcv-0025
  text: "Can you put the coffee machine on?"
  tasks:
    - "switching put s | theme=the coffee machine | state=on"
- id: hcv-0026
  text: "Put the lights on in the hallway, please."
  tasks:
    - "switching Put s | theme=the lights | state=on | location=in the hallway"
- id: hcv-0027
  text: "put the radio on and then come and find me in the study"
  tasks:
    - "switching put s | theme=the radio | state=on"
    - "motion come s"
    - "searching find s | theme=me | location=in the study"
- id: hcv-0028
  text: "Stop at the bottom of the stairs."
  tasks:
    - "motion Stop s | goal=at the bottom of the stairs"
- id: hcv-0029
  text: "stop by the laundry room and grab the detergent"
  tasks:
    - "motion stop s | goal=by the laundry room"
    - "taking grab s | theme=the detergent"
- id: hcv-0030
  text: "Stop the blender!"
  tasks:
    - "switching Stop s | theme=the blender"
- id: hcv-0031
  text: "Put the kettle back on the stand."
  tasks:
    - "placing Put s | theme=the kettle | goal=on the stand"
  note: "put X on a place is placing"
- id: hcv-0032
  text: "Could you put the heating on? It's freezing."
  tasks:
    - "switching put s | theme=the heating | state=on"
- id: hcv-0033
  text: "Provided the laundry is dry, bring it upstairs."
  tasks:
    - "check_state is c | theme=the laundry | state=dry"
    - "bringing bring dp | theme=it->the laundry | direction=upstairs"
- id: hcv-0034
  text: "If the bread maker is finished, switch it off."
  tasks:
    - "check_state is c | theme=the bread maker | state=finished"
    - "switching switch dp | theme=it->the bread maker | state=off"
- id: hcv-0035
  text: "When the pasta is ready, turn off the hob."
  tasks:
    - "check_state is c | theme=the pasta | state=ready"
    - "switching turn dp | state=off | theme=the hob"
- id: hcv-0036
  text: "if the kettle is boiling switch it off"
  tasks:
    - "check_state is c | theme=the kettle | state=boiling"
    - "switching switch dp | theme=it->the kettle | state=off"
- id: hcv-0037
  text: "In case the printer is jammed, open the side panel."
  tasks:
    - "check_state is c | theme=the printer | state=jammed"
    - "opening open dp | theme=the side panel"
- id: hcv-0038
  text: "If the bathtub is full, turn the tap off."
  tasks:
    - "check_state is c | theme=the bathtub | state=full"
    - "switching turn dp | theme=the tap | state=off"
- id: hcv-0039
  text: "as long as the phone is charged, bring it to me"
  tasks:
    - "check_state is c | theme=the phone | state=charged"
    - "bringing bring dp | theme=it->the phone | beneficiary=to me"
- id: hcv-0040
  text: "Provided the oven is preheated, put the tray in."
  tasks:
    - "check_state is c | theme=the oven | state=preheated"
    - "placing put dp | theme=the tray"
- id: hcv-0041
  text: "If the dryer is still running, close the laundry room door."
  tasks:
    - "check_state is c | theme=the dryer | state=running"
    - "closing close dp | theme=the laundry room door"
- id: hcv-0042
  text: "if the toast is done take it out and put it on a plate"
  tasks:
    - "check_state is c | theme=the toast | state=done"
    - "taking take dp | theme=it->the toast"
    - "placing put dp | theme=it->the toast | goal=on a plate"
- id: hcv-0043
  text: "Bring me some crackers if there are any left."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=some crackers"
    - "check_state are c | theme=any->some crackers"
- id: hcv-0044
  text: "Let me know if the garage door is open."
  tasks:
    - "check_state is s | theme=the garage door | state=open"
  note: "embedded question: a state test with no dependents"
- id: hcv-0045
  text: "can you tell me whether the freezer is closed"
  tasks:
    - "check_state is s | theme=the freezer | state=closed"
- id: hcv-0046
  text: "is the dishwasher empty? if it is put the dirty mugs inside"
  tasks:
    - "check_state is c | theme=the dishwasher | state=empty"
    - "check_state is c | theme=it->the dishwasher"
    - "placing put dp | theme=the dirty mugs | goal=inside"
- id: hcv-0047
  text: "is the hallway light on? if it is turn it off please"
  tasks:
    - "check_state is c | theme=the hallway light | state=on"
    - "check_state is c | theme=it->the hallway light"
    - "switching turn dp | theme=it->the hallway light | state=off"
- id: hcv-0048
  text: "are the curtains open if they are close them"
  tasks:
    - "check_state are c | theme=the curtains | state=open"
    - "check_state are c | theme=they->the curtains"
    - "closing close dp | theme=them->the curtains"
- id: hcv-0049
  text: "If there's a clean mug in the cupboard, bring it to Grandma."
  tasks:
    - "check_state 's c | theme=a clean mug | location=in the cupboard"
    - "bringing bring dp | theme=it->a clean mug | beneficiary=to Grandma"
- id: hcv-0050
  text: "If the heater is plugged in, switch it on."
  tasks:
    - "check_state is c | theme=the heater | state=plugged in"
    - "switching switch dp | theme=it->the heater | state=on"
- id: hcv-0051
  text: "In case the baby is asleep, close the nursery door quietly."
  tasks:
    - "check_state is c | theme=the baby | state=asleep"
    - "closing close dp | theme=the nursery door | manner=quietly"
- id: hcv-0052
  text: "When the washing is dry, take it off the line."
  tasks:
    - "check_state is c | theme=the washing | state=dry"
    - "taking take dp | theme=it->the washing | source=off the line"
- id: hcv-0053
  text: "if the ice cream is melting put it back in the freezer"
  tasks:
    - "check_state is c | theme=the ice cream | state=melting"
    - "placing put dp | theme=it->the ice cream | goal=in the freezer"
- id: hcv-0054
  text: "Provided the computer is idle, shut it down."
  tasks:
    - "check_state is c | theme=the computer | state=idle"
    - "switching shut dp | theme=it->the computer | state=down"
  note: "'shut down' a computer is switching"
- id: hcv-0055
  text: "The charger is on the kitchen table. Bring it to me please."
  tasks:
    - "bringing Bring s | theme=it | beneficiary=to me"
  note: "a plain statement only gives context"
- id: hcv-0056
  text: "The vase is on the shelf. Put these flowers in it."
  tasks:
    - "placing Put s | theme=these flowers | goal=in it"
- id: hcv-0057
  text: "The car keys are in my coat pocket, go get them."
  tasks:
    - "motion go s"
    - "bringing get s | theme=them"
- id: hcv-0058
  text: "The problem is the bathroom fan is broken. Open the bathroom window instead."
  tasks:
    - "opening Open s | theme=the bathroom window"
- id: hcv-0059
  text: "Here's the thing, the cat is outside. Close the cat flap."
  tasks:
    - "closing Close s | theme=the cat flap"
- id: hcv-0060
  text: "It's in the top drawer. Fetch it for me."
  tasks:
    - "bringing Fetch s | theme=it | beneficiary=for me"
- id: hcv-0061
  text: "The kids are at school so turn off the lights in their rooms."
  tasks:
    - "switching turn s | state=off | theme=the lights | location=in their rooms"
- id: hcv-0062
  text: "It is really hot in here. Turn the fan on."
  tasks:
    - "switching Turn s | theme=the fan | state=on"
- id: hcv-0063
  text: "The milk might be in the door of the fridge, bring it here"
  tasks:
    - "check_state be c | theme=The milk | location=in the door of the fridge"
    - "bringing bring dp | theme=it->The milk | goal=here"
- id: hcv-0064
  text: "I'm pretty sure my sunglasses are in the car. Fetch them for me."
  tasks:
    - "check_state are c | theme=my sunglasses | location=in the car"
    - "bringing Fetch dp | theme=them->my sunglasses | beneficiary=for me"
- id: hcv-0065
  text: "I guess the batteries are in the kitchen drawer, could you bring me some?"
  tasks:
    - "check_state are c | theme=the batteries | location=in the kitchen drawer"
    - "bringing bring dp | beneficiary=me | theme=some->the batteries"
- id: hcv-0066
  text: "Bring Dad his reading glasses, I think they're on the piano."
  tasks:
    - "bringing Bring dp | beneficiary=Dad | theme=his reading glasses"
    - "check_state 're c | theme=they->his reading glasses | location=on the piano"
  note: "hedge after the request"
- id: hcv-0067
  text: "Please fetch the first aid kit. It should be under the bathroom sink."
  tasks:
    - "bringing fetch dp | theme=the first aid kit"
    - "check_state be c | theme=It->the first aid kit | location=under the bathroom sink"
- id: hcv-0068
  text: "My wallet is probably on the dresser. Could you bring it down?"
  tasks:
    - "check_state is c | theme=My wallet | location=on the dresser"
    - "bringing bring dp | theme=it->My wallet"
- id: hcv-0069
  text: "I told Ella the cake is in the oven."
  tasks: []
- id: hcv-0070
  text: "Sara says the printer in the office is broken again."
  tasks: []
- id: hcv-0071
  text: "The thing is, the dog is hungry. Give him some food."
  tasks:
    - "bringing Give s | beneficiary=him | theme=some food"
- id: hcv-0072
  text: "The back door is open and it's letting the cold in, close it."
  tasks:
    - "closing close s | theme=it"
- id: hcv-0073
  text: "Check the laundry basket for my other sock."
  tasks:
    - "searching Check s | location=the laundry basket | theme=my other sock"
- id: hcv-0074
  text: "search the car for my sunglasses"
  tasks:
    - "searching search s | location=the car | theme=my sunglasses"
- id: hcv-0075
  text: "Could you look in the freezer for the peas?"
  tasks:
    - "searching look s | location=in the freezer | theme=the peas"
- id: hcv-0076
  text: "Check the bookshelf for the atlas and bring it to Lucas."
  tasks:
    - "searching Check s | location=the bookshelf | theme=the atlas"
    - "bringing bring s | theme=it->the atlas | beneficiary=to Lucas"
- id: hcv-0077
  text: "Give the cat her toy mouse."
  tasks:
    - "bringing Give s | beneficiary=the cat | theme=her toy mouse"
- id: hcv-0078
  text: "Hand Dad the newspaper."
  tasks:
    - "bringing Hand s | beneficiary=Dad | theme=the newspaper"
- id: hcv-0079
  text: "Bring the kids their lunchboxes."
  tasks:
    - "bringing Bring s | beneficiary=the kids | theme=their lunchboxes"
- id: hcv-0080
  text: "Could you pass my brother the salt?"
  tasks:
    - "bringing pass s | beneficiary=my brother | theme=the salt"
- id: hcv-0081
  text: "Bring Dr Okafor a glass of water."
  tasks:
    - "bringing Bring s | beneficiary=Dr Okafor | theme=a glass of water"
- id: hcv-0082
  text: "Give this letter to Mr Hughes."
  tasks:
    - "bringing Give s | theme=this letter | beneficiary=to Mr Hughes"
- id: hcv-0083
  text: "Deliver the flowers to Aunt Rosa."
  tasks:
    - "bringing Deliver s | theme=the flowers | beneficiary=to Aunt Rosa"
- id: hcv-0084
  text: "Take the parcel to Mrs Lee in the living room."
  tasks:
    - "bringing Take s | theme=the parcel | beneficiary=to Mrs Lee | goal=in the living room"
- id: hcv-0085
  text: "Bring the blanket to Chloe in the nursery."
  tasks:
    - "bringing Bring s | theme=the blanket | beneficiary=to Chloe | goal=in the nursery"
- id: hcv-0086
  text: "Carry the toolbox from the shed to the kitchen."
  tasks:
    - "bringing Carry s | theme=the toolbox | source=from the shed | goal=to the kitchen"
- id: hcv-0087
  text: "bring the spare chair from the office into the dining room"
  tasks:
    - "bringing bring s | theme=the spare chair | source=from the office | goal=into the dining room"
- id: hcv-0088
  text: "Put the wet towels on the radiator to dry."
  tasks:
    - "placing Put s | theme=the wet towels | goal=on the radiator"
- id: hcv-0089
  text: "Leave the dough on the counter so it can rise."
  tasks:
    - "placing Leave s | theme=the dough | goal=on the counter"
- id: hcv-0090
  text: "Put the roses in a vase so they last longer."
  tasks:
    - "placing Put s | theme=the roses | goal=in a vase"
- id: hcv-0091
  text: "Come over here."
  tasks:
    - "motion Come s | goal=here"
- id: hcv-0092
  text: "Come here quickly."
  tasks:
    - "motion Come s | goal=here | manner=quickly"
- id: hcv-0093
  text: "come here a sec"
  tasks:
    - "motion come s | goal=here"
- id: hcv-0094
  text: "Fetch the TV guide if it's on the coffee table."
  tasks:
    - "bringing Fetch dp | theme=the TV guide"
    - "check_state 's c | theme=it->the TV guide | location=on the coffee table"
- id: hcv-0095
  text: "If the cat's bowl is on the floor, pick it up."
  tasks:
    - "check_state is c | theme=the cat's bowl | location=on the floor"
    - "taking pick dp | theme=it->the cat's bowl"
- id: hcv-0096
  text: "grab the sunscreen if it's on the shelf in the bathroom"
  tasks:
    - "taking grab dp | theme=the sunscreen"
    - "check_state 's c | theme=it->the sunscreen | location=on the shelf in the bathroom"
- id: hcv-0097
  text: "If my laptop is on the bed, put it on the desk."
  tasks:
    - "check_state is c | theme=my laptop | location=on the bed"
    - "placing put dp | theme=it->my laptop | goal=on the desk"
- id: hcv-0098
  text: "Is the lamp on the side table on? If it is, turn it off."
  tasks:
    - "check_state Is c | theme=the lamp on the side table | state=on@2"
    - "check_state is c | theme=it->the lamp on the side table"
    - "switching turn dp | theme=it->the lamp on the side table | state=off"
- id: hcv-0099
  text: "If the keys are on the counter, put them in my bag."
  tasks:
    - "check_state are c | theme=the keys | location=on the counter"
    - "placing put dp | theme=them->the keys | goal=in my bag"
- id: hcv-0100
  text: "hand me the scissors if they're on the desk"
  tasks:
    - "bringing hand dp | beneficiary=me | theme=the scissors"
    - "check_state 're c | theme=they->the scissors | location=on the desk"
- id: hcv-0101
  text: "In case the bathroom tap is dripping, turn it off properly."
  tasks:
    - "check_state is c | theme=the bathroom tap | state=dripping"
    - "switching turn dp | theme=it->the bathroom tap | state=off | manner=properly"
- id: hcv-0102
  text: "In case Grandma is awake, bring her a cup of tea."
  tasks:
    - "check_state is c | theme=Grandma | state=awake"
    - "bringing bring dp | beneficiary=her | theme=a cup of tea"
- id: hcv-0103
  text: "Put a towel on the floor in case the washing machine is leaking again."
  tasks:
    - "placing Put dp | theme=a towel | goal=on the floor"
    - "check_state is c | theme=the washing machine | state=leaking"
- id: hcv-0104
  text: "just in case the oven is still on, switch it off"
  tasks:
    - "check_state is c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
- id: hcv-0105
  text: "Before anything else, open the windows in the lounge."
  tasks:
    - "opening open s | theme=the windows | location=in the lounge"
- id: hcv-0106
  text: "First of all, switch the dehumidifier off."
  tasks:
    - "switching switch s | theme=the dehumidifier | state=off"
- id: hcv-0107
  text: "After that, put the cushions back on the sofa."
  tasks:
    - "placing put s | theme=the cushions | goal=on the sofa"
- id: hcv-0108
  text: "Before you leave the kitchen, close the fridge door."
  tasks:
    - "closing close s | theme=the fridge door"
- id: hcv-0109
  text: "Once you've closed the oven, turn the extractor fan off."
  tasks:
    - "closing closed s | theme=the oven"
    - "switching turn s | theme=the extractor fan | state=off"
- id: hcv-0110
  text: "Should the front door be open, close it."
  tasks:
    - "check_state be c | theme=the front door | state=open"
    - "closing close dp | theme=it->the front door"
- id: hcv-0111
  text: "Should you see my glasses anywhere, put them on my nightstand."
  tasks:
    - "searching see c | theme=my glasses"
    - "placing put dp | theme=them->my glasses | goal=on my nightstand"
- id: hcv-0112
  text: "Should you not find the hammer in the toolbox, check the garage shelf."
  tasks:
    - "searching find c | theme=the hammer | location=in the toolbox"
    - "searching check dn | location=the garage shelf"
- id: hcv-0113
  text: "If you happen to find my ring, put it in the dish by the sink."
  tasks:
    - "searching find c | theme=my ring"
    - "placing put dp | theme=it->my ring | goal=in the dish by the sink"
- id: hcv-0114
  text: "Unless the soup is already hot, put it on the stove."
  tasks:
    - "check_state is c | theme=the soup | state=hot"
    - "placing put dn | theme=it->the soup | goal=on the stove"
- id: hcv-0115
  text: "Unless the window is already shut, close it."
  tasks:
    - "check_state is c | theme=the window | state=shut"
    - "closing close dn | theme=it->the window"
- id: hcv-0116
  text: "Unless Ryan is still sleeping, open his curtains."
  tasks:
    - "check_state is c | theme=Ryan | state=sleeping"
    - "opening open dn | theme=his curtains"
- id: hcv-0117
  text: "Turn the lamp on unless the overhead light is already on."
  tasks:
    - "switching Turn dn | theme=the lamp | state=on"
    - "check_state is c | theme=the overhead light | state=on"
- id: hcv-0118
  text: "If the tv is on, turn it off. Then close the living room door."
  tasks:
    - "check_state is c | theme=the tv | state=on"
    - "switching turn dp | theme=it->the tv | state=off"
    - "closing close s | theme=the living room door"
- id: hcv-0119
  text: "Close the blinds, and if the desk lamp is off, switch it on, and after that come find me."
  tasks:
    - "closing Close s | theme=the blinds"
    - "check_state is c | theme=the desk lamp | state=off"
    - "switching switch dp | theme=it->the desk lamp | state=on"
    - "motion come s"
    - "searching find s | theme=me"
  note: "sequential tasks on both sides of a conditional in one sentence"
- id: hcv-0120
  text: "Go to the study, switch on the computer, and if the printer is off, turn it on as well."
  tasks:
    - "motion Go s | goal=to the study"
    - "switching switch s | state=on | theme=the computer"
    - "check_state is c | theme=the printer | state=off"
    - "switching turn dp | theme=it->the printer | state=on"
- id: hcv-0121
  text: "Put the groceries on the counter and open the fridge, and if the milk is there already, bring it to me."
  tasks:
    - "placing Put s | theme=the groceries | goal=on the counter"
    - "opening open s | theme=the fridge"
    - "check_state is c | theme=the milk | location=there->the fridge"
    - "bringing bring dp | theme=it->the milk | beneficiary=to me"
- id: hcv-0122
  text: "Take the casserole out of the oven and if the oven is still on, switch it off, then put the casserole on the table."
  tasks:
    - "taking Take s | theme=the casserole | source=out of the oven"
    - "check_state is c | theme=the oven | state=on"
    - "switching switch dp | theme=it->the oven | state=off"
    - "placing put s | theme=the casserole | goal=on the table"
- id: hcv-0123
  text: "go see if the back door is locked"
  tasks:
    - "motion go s"
    - "check_state see s | theme=the back door | state=locked"
- id: hcv-0124
  text: "Go and check whether the car windows are up."
  tasks:
    - "motion Go s"
    - "check_state check s | theme=the car windows | state=up"
- id: hcv-0125
  text: "Could you pop upstairs and see if Lily's light is still on?"
  tasks:
    - "motion pop s | direction=upstairs"
    - "check_state see s | theme=Lily's light | state=on"
- id: hcv-0126
  text: "Check whether the tap is closed, and if it's running, shut it off."
  tasks:
    - "check_state Check s | theme=the tap | state=closed"
    - "check_state 's c | theme=it->the tap | state=running"
    - "switching shut dp | theme=it->the tap | state=off"
- id: hcv-0127
  text: "Fetch the hot water bottle for Nan. It's probably in the linen cupboard."
  tasks:
    - "bringing Fetch dp | theme=the hot water bottle | beneficiary=for Nan"
    - "check_state 's c | theme=It->the hot water bottle | location=in the linen cupboard"
- id: hcv-0128
  text: "Bring me the stapler, it might be on Ravi's desk."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=the stapler"
    - "check_state be c | theme=it->the stapler | location=on Ravi's desk"
- id: hcv-0129
  text: "go to the kitchen open the top cupboard grab the honey and bring it to me"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "opening open s | theme=the top cupboard"
    - "taking grab s | theme=the honey"
    - "bringing bring s | theme=it->the honey | beneficiary=to me"
- id: hcv-0130
  text: "go to the pantry see if there are any onions and if there are bring them to the kitchen"
  tasks:
    - "motion go s | goal=to the pantry"
    - "check_state see c | theme=any onions"
    - "check_state are@2 c"
    - "bringing bring dp | theme=them->any onions | goal=to the kitchen"
- id: hcv-0131
  text: "walk to the hallway check if the radiator is on and if it isn't turn it on"
  tasks:
    - "motion walk s | goal=to the hallway"
    - "check_state check c | theme=the radiator | state=on"
    - "check_state is@2 c | theme=it->the radiator"
    - "switching turn dn | theme=it->the radiator | state=on"
- id: hcv-0132
  text: "Find my blue folder, and if you can't, just bring me the red one."
  tasks:
    - "searching Find c | theme=my blue folder"
    - "bringing bring dn | beneficiary=me | theme=the red one"
- id: hcv-0133
  text: "Look for a lighter in the kitchen drawer; failing that, check the garage."
  tasks:
    - "searching Look c | theme=a lighter | location=in the kitchen drawer"
    - "searching check dn | location=the garage"
- id: hcv-0134
  text: "See if you can find the spare key under the mat. If not, come back and tell me."
  tasks:
    - "searching find c | theme=the spare key | location=under the mat"
    - "motion come dn"
- id: hcv-0135
  text: "If the bin is full, take the bag out to the wheelie bin, or else just close the lid."
  tasks:
    - "check_state is c | theme=the bin | state=full"
    - "bringing take dp | theme=the bag | goal=to the wheelie bin"
    - "closing close dn | theme=the lid"
- id: hcv-0136
  text: "If Ethan isn't in his room, turn off his computer."
  tasks:
    - "check_state is c | theme=Ethan | location=in his room"
    - "switching turn dn | state=off | theme=his computer"
- id: hcv-0137
  text: "if the bedroom door's shut open it"
  tasks:
    - "check_state 's c | theme=the bedroom door | state=shut"
    - "opening open dp | theme=it->the bedroom door"
- id: hcv-0138
  text: "Once you find the dog's lead, bring it to the front door."
  tasks:
    - "searching find c | theme=the dog's lead"
    - "bringing bring dp | theme=it->the dog's lead | goal=to the front door"
- id: hcv-0139
  text: "The bathroom light may be on. Switch it off if so."
  tasks:
    - "check_state be c | theme=The bathroom light | state=on"
    - "switching Switch dp | theme=it->The bathroom light | state=off"
- id: hcv-0140
  text: "Chances are the back door is open. If it is, shut it, and if not, leave it be."
  tasks:
    - "check_state is c | theme=the back door | state=open"
    - "check_state is c | theme=it->the back door"
    - "closing shut dp | theme=it->the back door"
- id: hcv-0141
  text: "Maybe the heater is still on in Zoe's room? If it is, switch it off."
  tasks:
    - "check_state is c | theme=the heater | state=on | location=in Zoe's room"
    - "check_state is c | theme=it->the heater"
    - "switching switch dp | theme=it->the heater | state=off"
- id: hcv-0142
  text: "Get me a clean shirt from the wardrobe if there is one, otherwise bring the grey hoodie."
  tasks:
    - "bringing Get dp | beneficiary=me | theme=a clean shirt | source=from the wardrobe"
    - "check_state is c | theme=one->a clean shirt"
    - "bringing bring dn | theme=the grey hoodie"
- id: hcv-0143
  text: "Switch on the porch lamp, and in case the doorbell camera is off, turn that on too."
  tasks:
    - "switching Switch s | state=on | theme=the porch lamp"
    - "check_state is c | theme=the doorbell camera | state=off"
    - "switching turn dp | theme=that->the doorbell camera | state=on"
- id: hcv-0144
  text: "If you can't find the cat, don't worry, just come back to the kitchen."
  tasks:
    - "searching find c | theme=the cat"
    - "motion come dn | goal=to the kitchen"
- id: hcv-0145
  text: "Bring me the red mug, no, actually the blue one."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=the blue one"
  note: "self-correction: the corrected theme counts"
- id: hcv-0146
  text: "turn on the kitchen light, sorry, I mean the hallway light"
  tasks:
    - "switching turn s | state=on | theme=the hallway light"
- id: hcv-0147
  text: "Go to the bathroom, wait, no, go to the laundry room."
  tasks:
    - "motion go s | goal=to the laundry room"
  note: "self-correction: only the corrected request is a task"
- id: hcv-0148
  text: "Put it in the drawer, um, actually put it on the shelf."
  tasks:
    - "placing put s | theme=it | goal=on the shelf"
- id: hcv-0149
  text: "Switch off the fan, no, the air conditioner."
  tasks:
    - "switching Switch s | state=off | theme=the air conditioner"
- id: hcv-0150
  text: "fetch my blue scarf uh sorry my green scarf from the closet"
  tasks:
    - "bringing fetch s | theme=my green scarf | source=from the closet"
- id: hcv-0151
  text: "Close the curtains before it gets dark."
  tasks:
    - "closing Close s | theme=the curtains"
- id: hcv-0152
  text: "Put the milk in the fridge so it doesn't go off."
  tasks:
    - "placing Put s | theme=the milk | goal=in the fridge"
- id: hcv-0153
  text: "When you get a minute, put the books back on the shelf."
  tasks:
    - "placing put s | theme=the books | goal=on the shelf"
- id: hcv-0154
  text: "Open the window so the room gets some fresh air."
  tasks:
    - "opening Open s | theme=the window"
- id: hcv-0155
  text: "Turn the oven on, I'll get the pizza ready."
  tasks:
    - "switching Turn s | theme=the oven | state=on"
- id: hcv-0156
  text: "Leave the keys on the hook so I know where they are."
  tasks:
    - "placing Leave s | theme=the keys | goal=on the hook"
- id: hcv-0157
  text: "Open the dog door if Max is outside."
  tasks:
    - "opening Open dp | theme=the dog door"
    - "check_state is c | theme=Max | location=outside"
- id: hcv-0158
  text: "take the pie out of the oven if it's golden"
  tasks:
    - "taking take dp | theme=the pie | source=out of the oven"
    - "check_state 's c | theme=it->the pie | state=golden"
- id: hcv-0159
  text: "Give Nora her inhaler if she is in the garden."
  tasks:
    - "bringing Give dp | beneficiary=Nora | theme=her inhaler"
    - "check_state is c | theme=she->Nora | location=in the garden"
- id: hcv-0160
  text: "Switch on the hall light as long as the kids are still up."
  tasks:
    - "switching Switch dp | state=on | theme=the hall light"
    - "check_state are c | theme=the kids | state=up"
- id: hcv-0161
  text: "In case the guests are here already, open the front door."
  tasks:
    - "check_state are c | theme=the guests | location=here"
    - "opening open dp | theme=the front door"
- id: hcv-0162
  text: "In case the dishwasher is full, switch it on."
  tasks:
    - "check_state is c | theme=the dishwasher | state=full"
    - "switching switch dp | theme=it->the dishwasher | state=on"
- id: hcv-0163
  text: "in case my phone is in the bedroom bring it here"
  tasks:
    - "check_state is c | theme=my phone | location=in the bedroom"
    - "bringing bring dp | theme=it->my phone | goal=here"
- id: hcv-0164
  text: "Before bed, close all the windows."
  tasks:
    - "closing close s | theme=all the windows"
- id: hcv-0165
  text: "Afterwards, come back to the sofa."
  tasks:
    - "motion come s | goal=to the sofa"
- id: hcv-0166
  text: "If the lamp is off, turn it on, and afterwards bring me my book."
  tasks:
    - "check_state is c | theme=the lamp | state=off"
    - "switching turn dp | theme=it->the lamp | state=on"
    - "bringing bring s | beneficiary=me | theme=my book"
- id: hcv-0167
  text: "go check whether the stove is off, then come back"
  tasks:
    - "motion go s"
    - "check_state check s | theme=the stove | state=off"
    - "motion come s"
- id: hcv-0168
  text: "Run upstairs and see whether the bathroom tap is off."
  tasks:
    - "motion Run s | direction=upstairs"
    - "check_state see s | theme=the bathroom tap | state=off"
- id: hcv-0169
  text: "Once the kettle is boiled, switch it off and bring me a cup."
  tasks:
    - "check_state is c | theme=the kettle | state=boiled"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "bringing bring dp | beneficiary=me | theme=a cup"
- id: hcv-0170
  text: "If the blinds are down, open them; then turn on the reading lamp."
  tasks:
    - "check_state are c | theme=the blinds | state=down"
    - "opening open dp | theme=them->the blinds"
    - "switching turn s | state=on | theme=the reading lamp"
- id: hcv-0171
  text: "As long as the door is closed, turn on the air purifier."
  tasks:
    - "check_state is c | theme=the door | state=closed"
    - "switching turn dp | state=on | theme=the air purifier"
- id: hcv-0172
  text: "provided that the laptop is charged, put it in my bag"
  tasks:
    - "check_state is c | theme=the laptop | state=charged"
    - "placing put dp | theme=it->the laptop | goal=in my bag"
- id: hcv-0173
  text: "If the bread is sliced, put it in the basket."
  tasks:
    - "check_state is c | theme=the bread | state=sliced"
    - "placing put dp | theme=it->the bread | goal=in the basket"
- id: hcv-0174
  text: "provided the floor is mopped, bring the chairs back in"
  tasks:
    - "check_state is c | theme=the floor | state=mopped"
    - "bringing bring dp | theme=the chairs"
- id: hcv-0175
  text: "If the car is parked in the garage, close the garage door."
  tasks:
    - "check_state is c | theme=the car | state=parked | location=in the garage"
    - "closing close dp | theme=the garage door"
- id: hcv-0176
  text: "When the laundry is folded, carry it to the bedroom."
  tasks:
    - "check_state is c | theme=the laundry | state=folded"
    - "bringing carry dp | theme=it->the laundry | goal=to the bedroom"
- id: hcv-0177
  text: "If the microwave is beeping, open it and take the soup out."
  tasks:
    - "check_state is c | theme=the microwave | state=beeping"
    - "opening open dp | theme=it->the microwave"
    - "taking take dp | theme=the soup"
- id: hcv-0178
  text: "in case the bath is overflowing turn the taps off"
  tasks:
    - "check_state is c | theme=the bath | state=overflowing"
    - "switching turn dp | theme=the taps | state=off"
- id: hcv-0179
  text: "Provided the parcel is wrapped, give it to Hannah."
  tasks:
    - "check_state is c | theme=the parcel | state=wrapped"
    - "bringing give dp | theme=it->the parcel | beneficiary=to Hannah"
- id: hcv-0180
  text: "If the printer is switched off, turn it on."
  tasks:
    - "check_state is c | theme=the printer | state=off"
    - "switching turn dp | theme=it->the printer | state=on"
- id: hcv-0181
  text: "If the windows are fogged up, open the bathroom door."
  tasks:
    - "check_state are c | theme=the windows | state=fogged up"
    - "opening open dp | theme=the bathroom door"
- id: hcv-0182
  text: "If the water is boiling, switch off the hob and bring me the teapot."
  tasks:
    - "check_state is c | theme=the water | state=boiling"
    - "switching switch dp | state=off | theme=the hob"
    - "bringing bring dp | beneficiary=me | theme=the teapot"
- id: hcv-0183
  text: "Provided the baby is sleeping, switch the radio off."
  tasks:
    - "check_state is c | theme=the baby | state=sleeping"
    - "switching switch dp | theme=the radio | state=off"
- id: hcv-0184
  text: "Providing the door is unlocked, go into the garage and grab the drill."
  tasks:
    - "check_state is c | theme=the door | state=unlocked"
    - "motion go dp | goal=into the garage"
    - "taking grab dp | theme=the drill"
- id: hcv-0185
  text: "Assuming the oven is heated, put the bread in."
  tasks:
    - "check_state is c | theme=the oven | state=heated"
    - "placing put dp | theme=the bread"
- id: hcv-0186
  text: "In case the lights are dimmed, switch them back on."
  tasks:
    - "check_state are c | theme=the lights | state=dimmed"
    - "switching switch dp | theme=them->the lights | state=on"
- id: hcv-0187
  text: "When the potatoes are cooked, switch the stove off."
  tasks:
    - "check_state are c | theme=the potatoes | state=cooked"
    - "switching switch dp | theme=the stove | state=off"
- id: hcv-0188
  text: "The mug is on the counter. Put it in the sink."
  tasks:
    - "placing Put s | theme=it | goal=in the sink"
  note: "a plain statement only gives context"
- id: hcv-0189
  text: "Your lunch is in the fridge."
  tasks: []
- id: hcv-0190
  text: "The remote control is under the cushion, by the way."
  tasks: []
- id: hcv-0191
  text: "The dog is in the garden again. Close the back door."
  tasks:
    - "closing Close s | theme=the back door"
- id: hcv-0192
  text: "It's cold in here, close the bedroom window."
  tasks:
    - "closing close s | theme=the bedroom window"
- id: hcv-0193
  text: "The problem is that the charger is broken."
  tasks: []
- id: hcv-0194
  text: "The good news is that the package is here. Bring it to the kitchen."
  tasks:
    - "bringing Bring s | theme=it | goal=to the kitchen"
- id: hcv-0195
  text: "The towels are in the dryer. Take them out and put them on my bed."
  tasks:
    - "taking Take s | theme=them"
    - "placing put s | theme=them | goal=on my bed"
- id: hcv-0196
  text: "the light in the garage is on, i saw it earlier. switch it off"
  tasks:
    - "switching switch s | theme=it | state=off"
  note: "a plain statement of fact is context, not a test"
- id: hcv-0197
  text: "Mum is in the shower. Bring her a towel."
  tasks:
    - "bringing Bring s | beneficiary=her | theme=a towel"
- id: hcv-0198
  text: "Jack's shoes are by the door. Put them in the closet."
  tasks:
    - "placing Put s | theme=them | goal=in the closet"
- id: hcv-0199
  text: "the thing is i'm really tired, could you close the curtains"
  tasks:
    - "closing close s | theme=the curtains"
- id: hcv-0200
  text: "The point is the kitchen is a mess. Pick up the cups from the floor."
  tasks:
    - "taking Pick s | theme=the cups | source=from the floor"
- id: hcv-0201
  text: "The remote is probably under the cushion. Bring it to me."
  tasks:
    - "check_state is c | theme=The remote | location=under the cushion"
    - "bringing Bring dp | theme=it->The remote | beneficiary=to me"
  note: "hedged ('probably'), unlike a plain statement"
- id: hcv-0202
  text: "I reckon the scissors are in the sewing box, get them for me."
  tasks:
    - "check_state are c | theme=the scissors | location=in the sewing box"
    - "bringing get dp | theme=them->the scissors | beneficiary=for me"
- id: hcv-0203
  text: "Perhaps the gate is still open; if so, close it."
  tasks:
    - "check_state is c | theme=the gate | state=open"
    - "closing close dp | theme=it->the gate"
- id: hcv-0204
  text: "I suspect the bathroom window is open. Shut it if it is."
  tasks:
    - "check_state is c | theme=the bathroom window | state=open"
    - "closing Shut dp | theme=it->the bathroom window"
    - "check_state is c | theme=it->the bathroom window"
- id: hcv-0205
  text: "Open the front door, and if the courier is there, take the parcel from him; either way, close the door afterwards."
  tasks:
    - "opening Open s | theme=the front door"
    - "check_state is c | theme=the courier | location=there"
    - "taking take dp | theme=the parcel | source=from him"
    - "closing close s | theme=the door"
- id: hcv-0206
  text: "Switch off the tv and, if the lamp is on, switch it off as well; after that, go to the kitchen."
  tasks:
    - "switching Switch s | state=off | theme=the tv"
    - "check_state is c | theme=the lamp | state=on"
    - "switching switch dp | theme=it->the lamp | state=off"
    - "motion go s | goal=to the kitchen"
- id: hcv-0207
  text: "First grab my keys from the bowl, then check if the car is locked, and if it isn't, lock it."
  tasks:
    - "taking grab s | theme=my keys | source=from the bowl"
    - "check_state check c | theme=the car | state=locked"
    - "check_state is@2 c | theme=it->the car"
    - "closing lock dn | theme=it->the car"
- id: hcv-0208
  text: "Put the shopping away, and in case the freezer is open, close it; then come and sit with me."
  tasks:
    - "placing Put s | theme=the shopping"
    - "check_state is c | theme=the freezer | state=open"
    - "closing close dp | theme=it->the freezer"
    - "motion come s"
- id: hcv-0209
  text: "Bring me a cushion and a blanket, and if the heater is off, turn it on, and after that close the door."
  tasks:
    - "bringing Bring s | beneficiary=me | theme=a cushion and a blanket"
    - "check_state is c | theme=the heater | state=off"
    - "switching turn dp | theme=it->the heater | state=on"
    - "closing close s | theme=the door"
- id: hcv-0210
  text: "go to the garage, and if the lights are on switch them off, then head back to the living room"
  tasks:
    - "motion go s | goal=to the garage"
    - "check_state are c | theme=the lights | state=on"
    - "switching switch dp | theme=them->the lights | state=off"
    - "motion head s | goal=to the living room"
- id: hcv-0211
  text: "go and see whether the baby is asleep"
  tasks:
    - "motion go s"
    - "check_state see s | theme=the baby | state=asleep"
- id: hcv-0212
  text: "head to the bathroom and check if the tap is dripping"
  tasks:
    - "motion head s | goal=to the bathroom"
    - "check_state check s | theme=the tap | state=dripping"
- id: hcv-0213
  text: "Could you nip into the kitchen and see if the oven is off?"
  tasks:
    - "motion nip s | goal=into the kitchen"
    - "check_state see s | theme=the oven | state=off"
- id: hcv-0214
  text: "walk to the front door check if it's locked then come back"
  tasks:
    - "motion walk s | goal=to the front door"
    - "check_state check s | theme=it | state=locked"
    - "motion come s"
- id: hcv-0215
  text: "go to the kitchen and find out if the kettle is boiled"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "check_state find s | theme=the kettle | state=boiled"
- id: hcv-0216
  text: "Should the dog be outside, open the back door for him."
  tasks:
    - "check_state be c | theme=the dog | location=outside"
    - "opening open dp | theme=the back door | beneficiary=for him"
- id: hcv-0217
  text: "Should you spot my earring on the floor, pick it up."
  tasks:
    - "searching spot c | theme=my earring | location=on the floor"
    - "taking pick dp | theme=it->my earring"
- id: hcv-0218
  text: "Should you not find the tape, bring me the glue instead."
  tasks:
    - "searching find c | theme=the tape"
    - "bringing bring dn | beneficiary=me | theme=the glue"
- id: hcv-0219
  text: "Should the milk be sour, pour... no, just put it in the sink."
  tasks:
    - "check_state be c | theme=the milk | state=sour"
    - "placing put dp | theme=it->the milk | goal=in the sink"
- id: hcv-0220
  text: "Turn the router off, and if that doesn't help, bring me my laptop."
  tasks:
    - "switching Turn c | theme=the router | state=off"
    - "bringing bring dn | beneficiary=me | theme=my laptop"
- id: hcv-0221
  text: "Open the jar, and if that fails, bring it to me."
  tasks:
    - "opening Open c | theme=the jar"
    - "bringing bring dn | theme=it->the jar | beneficiary=to me"
- id: hcv-0222
  text: "Look in the car for my phone and if that doesn't work check the garden"
  tasks:
    - "searching Look c | location=in the car | theme=my phone"
    - "searching check dn | location=the garden"
- id: hcv-0223
  text: "Give the keys to Mr Brown."
  tasks:
    - "bringing Give s | theme=the keys | beneficiary=to Mr Brown"
- id: hcv-0224
  text: "Take the mail to Mrs Garcia."
  tasks:
    - "bringing Take s | theme=the mail | beneficiary=to Mrs Garcia"
- id: hcv-0225
  text: "Bring Uncle Tom his coffee."
  tasks:
    - "bringing Bring s | beneficiary=Uncle Tom | theme=his coffee"
- id: hcv-0226
  text: "Hand Ms Wong the folder."
  tasks:
    - "bringing Hand s | beneficiary=Ms Wong | theme=the folder"
- id: hcv-0227
  text: "Could you deliver this note to Dr Singh in the study?"
  tasks:
    - "bringing deliver s | theme=this note | beneficiary=to Dr Singh | goal=in the study"
- id: hcv-0228
  text: "Check the fridge for eggs."
  tasks:
    - "searching Check s | location=the fridge | theme=eggs"
- id: hcv-0229
  text: "search the sofa for loose coins"
  tasks:
    - "searching search s | location=the sofa | theme=loose coins"
- id: hcv-0230
  text: "Check the hallway drawer for the torch, and if you find it, bring it to me."
  tasks:
    - "searching Check c | location=the hallway drawer | theme=the torch"
    - "searching find c | theme=it->the torch"
    - "bringing bring dp | theme=it->the torch | beneficiary=to me"
- id: hcv-0231
  text: "take the cake out of the oven"
  tasks:
    - "taking take s | theme=the cake | source=out of the oven"
- id: hcv-0232
  text: "Take the clothes out of the dryer and put them in the basket."
  tasks:
    - "taking Take s | theme=the clothes | source=out of the dryer"
    - "placing put s | theme=them->the clothes | goal=in the basket"
- id: hcv-0233
  text: "take the cups out and stack them on the shelf"
  tasks:
    - "taking take s | theme=the cups"
    - "placing stack s | theme=them->the cups | goal=on the shelf"
- id: hcv-0234
  text: "Take the rug out to the balcony."
  tasks:
    - "bringing Take s | theme=the rug | goal=to the balcony"
# A search followed by what to do with the thing, with no failure branch, is a
# plain sequence (docs/interpretation.md): the corpus had few of these next to many "if you
# find X, bring it" conditionals.
- id: hcv-0235
  text: "Find my phone and bring it to me."
  tasks:
    - "searching Find s | theme=my phone"
    - "bringing bring s | theme=it->my phone | beneficiary=to me"
- id: hcv-0236
  text: "find the sticky tape and put it back in the kitchen drawer"
  tasks:
    - "searching find s | theme=the sticky tape"
    - "placing put s | theme=it->the sticky tape | goal=in the kitchen drawer"
- id: hcv-0237
  text: "Could you find Tom's keys and give them to him?"
  tasks:
    - "searching find s | theme=Tom's keys"
    - "bringing give s | theme=them->Tom's keys | beneficiary=to him"
- id: hcv-0238
  text: "Please find a clean towel, then take it to the bathroom."
  tasks:
    - "searching find s | theme=a clean towel"
    - "bringing take s | theme=it->a clean towel | goal=to the bathroom"
- id: hcv-0239
  text: "Locate the remote and hand it to Grandpa."
  tasks:
    - "searching Locate s | theme=the remote"
    - "bringing hand s | theme=it->the remote | beneficiary=to Grandpa"
- id: hcv-0240
  text: "I need you to find my reading glasses and bring them over here."
  tasks:
    - "searching find s | theme=my reading glasses"
    - "bringing bring s | theme=them->my reading glasses | goal=over here"
- id: hcv-0241
  text: "find the dog's ball in the garden and throw it in the basket"
  tasks:
    - "searching find s | theme=the dog's ball | location=in the garden"
    - "placing throw s | theme=it->the dog's ball | goal=in the basket"
- id: hcv-0242
  text: "Can you find the charger for my laptop and plug it in by the sofa?"
  tasks:
    - "searching find s | theme=the charger for my laptop"
    - "placing plug s | theme=it->the charger for my laptop | goal=by the sofa"
- id: hcv-0243
  text: "Go find Lily's hat and give it to her."
  tasks:
    - "motion Go s"
    - "searching find s | theme=Lily's hat"
    - "bringing give s | theme=it->Lily's hat | beneficiary=to her"
- id: hcv-0244
  text: "Find me a pen, and put it on the desk next to the notepad."
  tasks:
    - "searching Find s | beneficiary=me | theme=a pen"
    - "placing put s | theme=it->a pen | goal=on the desk next to the notepad"
- id: hcv-0245
  text: "first find the tv remote, then bring it to the couch"
  tasks:
    - "searching find s | theme=the tv remote"
    - "bringing bring s | theme=it->the tv remote | goal=to the couch"
- id: hcv-0246
  text: "Would you find my wallet and bring it to the front door, please?"
  tasks:
    - "searching find s | theme=my wallet"
    - "bringing bring s | theme=it->my wallet | goal=to the front door"
# A negated request ("don't open the blinds") asks the robot not to act: it is
# no task, in a branch or outside one (as ha-0317, hc-0038 and hc-0055 have it).
- id: hcv-0247
  text: "In case the baby is asleep, don't turn on the tv, just bring me my book."
  tasks:
    - "check_state is c | theme=the baby | state=asleep"
    - "bringing bring dp | beneficiary=me | theme=my book"
- id: hcv-0248
  text: "Please don't open the window, it's freezing. Close the curtains instead."
  tasks:
    - "closing Close s | theme=the curtains"
- id: hcv-0249
  text: "bring me the remote but don't turn the tv on"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the remote"
- id: hcv-0250
  text: "If the dog is in the garden, do not open the back door, just go to the kitchen."
  tasks:
    - "check_state is c | theme=the dog | location=in the garden"
    - "motion go dp | goal=to the kitchen"
- id: hcv-0251
  text: "Take the laundry out of the machine, and don't put it in the dryer, hang it on the rack."
  tasks:
    - "taking Take s | theme=the laundry | source=out of the machine"
    - "placing hang s | theme=it->the laundry | goal=on the rack"
- id: hcv-0252
  text: "Never switch off the fridge. Switch off the kettle instead."
  tasks:
    - "switching Switch s | state=off | theme=the kettle"
- id: hcv-0253
  text: "Could you put the keys on the shelf? Don't give them to Tom."
  tasks:
    - "placing put s | theme=the keys | goal=on the shelf"
- id: hcv-0254
  text: "if the heater is on, don't switch it off, grandma is cold"
  tasks:
    - "check_state is c | theme=the heater | state=on"
- id: hcv-0255
  text: "Don't bring me coffee, I've had three already. Get me some water."
  tasks:
    - "bringing Get s | beneficiary=me | theme=some water"
- id: hcv-0256
  text: "Unless Anna is in the kitchen, don't unlock the back door."
  tasks:
    - "check_state is c | theme=Anna | location=in the kitchen"
- id: hcv-0257
  text: "Look for my glasses in the bedroom, but do not open the wardrobe."
  tasks:
    - "searching Look s | theme=my glasses | location=in the bedroom"
- id: hcv-0258
  text: "please don't move the papers on my desk, just close the laptop"
  tasks:
    - "closing close s | theme=the laptop"
# --- Second round: the kinds that failed on e_blind.yaml (he-*) and in the lead's own
# spot checks, in new wording: first-person context, "before you ...", "when you get a
# chance", "hand me", questions after an interjection, "check if X is Y" as one task,
# "leave it alone", hedges followed by a bare request, possessives, narrative verbs.
- id: hcv-0259
  text: "I can't find my reading glasses anywhere. Could you look in the study?"
  tasks:
    - "searching look s | location=in the study"
  note: "first-person context with a task word: no task"
- id: hcv-0260
  text: "i lost my phone again, can you check under the couch"
  tasks:
    - "searching check s | location=under the couch"
- id: hcv-0261
  text: "I couldn't find the scissors in the kitchen drawer. Please look for the scissors in the study."
  tasks:
    - "searching look s | theme=the scissors | location=in the study"
- id: hcv-0262
  text: "I left my umbrella in the car, so could you open the garage door for me?"
  tasks:
    - "opening open s | theme=the garage door | beneficiary=for me"
- id: hcv-0263
  text: "I can't reach the top shelf. Get the blue jar down for me."
  tasks:
    - "bringing Get s | theme=the blue jar | beneficiary=for me"
- id: hcv-0264
  text: "I've looked everywhere for the remote. Try the couch cushions."
  tasks:
    - "searching Try s | location=the couch cushions"
- id: hcv-0265
  text: "I can't find the cat. Could you search the garden?"
  tasks:
    - "searching search s | location=the garden"
- id: hcv-0266
  text: "we ran out of milk, so take the empty bottle to the kitchen"
  tasks:
    - "bringing take s | theme=the empty bottle | goal=to the kitchen"
- id: hcv-0267
  text: "I've already turned off the oven, just close the kitchen window."
  tasks:
    - "closing close s | theme=the kitchen window"
- id: hcv-0268
  text: "Before you come back, turn the porch light on."
  tasks:
    - "switching turn s | theme=the porch light | state=on"
  note: "a before-clause only says when: no task"
- id: hcv-0269
  text: "Close the oven door before you leave the kitchen."
  tasks:
    - "closing Close s | theme=the oven door"
- id: hcv-0270
  text: "before you come upstairs, bring me my slippers from the hallway"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my slippers | source=from the hallway"
- id: hcv-0271
  text: "Please open the windows in the lounge before the guests arrive."
  tasks:
    - "opening open s | theme=the windows | location=in the lounge"
- id: hcv-0272
  text: "When you get a chance, take the recycling out to the garage."
  tasks:
    - "bringing take s | theme=the recycling | goal=to the garage"
  note: "'when you get a chance' is politeness, not a condition"
- id: hcv-0273
  text: "when you have a moment close the bathroom window"
  tasks:
    - "closing close s | theme=the bathroom window"
- id: hcv-0274
  text: "If you get a minute, put the dishes in the sink."
  tasks:
    - "placing put s | theme=the dishes | goal=in the sink"
- id: hcv-0275
  text: "Whenever you're free, bring me the newspaper from the porch."
  tasks:
    - "bringing bring s | beneficiary=me | theme=the newspaper | source=from the porch"
- id: hcv-0276
  text: "Hand me the remote."
  tasks:
    - "bringing Hand s | beneficiary=me | theme=the remote"
- id: hcv-0277
  text: "could you hand Grandma her glasses"
  tasks:
    - "bringing hand s | beneficiary=Grandma | theme=her glasses"
- id: hcv-0278
  text: "Hand the keys to Tom, he's waiting at the door."
  tasks:
    - "bringing Hand s | theme=the keys | beneficiary=to Tom"
- id: hcv-0279
  text: "hey is the bathroom fan on? if it is switch it off"
  tasks:
    - "check_state is c | theme=the bathroom fan | state=on"
    - "check_state is c | theme=it->the bathroom fan"
    - "switching switch dp | theme=it->the bathroom fan | state=off"
- id: hcv-0280
  text: "oh is the dryer done? if so take the clothes out"
  tasks:
    - "check_state is c | theme=the dryer | state=done"
    - "taking take dp | theme=the clothes"
- id: hcv-0281
  text: "Robot, is the back door open? If it isn't, open it."
  tasks:
    - "check_state is c | theme=the back door | state=open"
    - "check_state is c | theme=it->the back door"
    - "opening open dn | theme=it->the back door"
- id: hcv-0282
  text: "um is anyone in the bathroom? if not, turn off the bathroom light"
  tasks:
    - "check_state is c | theme=anyone | location=in the bathroom"
    - "switching turn dn | state=off | theme=the bathroom light"
- id: hcv-0283
  text: "check whether the garage door is locked"
  tasks:
    - "check_state check s | theme=the garage door | state=locked"
  note: "the verb that governs the test is the one check_state task; the inner copula is not"
- id: hcv-0284
  text: "can u see whether the washing machine is still going"
  tasks:
    - "check_state see s | theme=the washing machine | state=going"
- id: hcv-0285
  text: "Go and see if the baby is asleep, and if she is, close her door."
  tasks:
    - "motion Go s"
    - "check_state see c | theme=the baby | state=asleep"
    - "check_state is@2 c | theme=she->the baby"
    - "closing close dp | theme=her door"
- id: hcv-0286
  text: "verify that the front door is locked, then come back to me"
  tasks:
    - "check_state verify s | theme=the front door | state=locked"
    - "motion come s | goal=to me"
- id: hcv-0287
  text: "The cake is cooling on the counter, leave it alone."
  tasks: []
  note: "leaving a thing alone asks the robot not to act"
- id: hcv-0288
  text: "Leave the window open, it's hot in here."
  tasks: []
- id: hcv-0289
  text: "leave the cat alone and bring me my book"
  tasks:
    - "bringing bring s | beneficiary=me | theme=my book"
- id: hcv-0290
  text: "The back gate's probably open again. Please close it."
  tasks:
    - "check_state 's c | theme=The back gate | state=open"
    - "closing close dp | theme=it->The back gate"
- id: hcv-0291
  text: "The bathroom light might still be on. Switch it off."
  tasks:
    - "check_state be c | theme=The bathroom light | state=on"
    - "switching Switch dp | theme=it->The bathroom light | state=off"
- id: hcv-0292
  text: "I think the garden gate is open, close it please"
  tasks:
    - "check_state is c | theme=the garden gate | state=open"
    - "closing close dp | theme=it->the garden gate"
- id: hcv-0293
  text: "If Maya's window is open, close it."
  tasks:
    - "check_state is c | theme=Maya's window | state=open"
    - "closing close dp | theme=it->Maya's window"
- id: hcv-0294
  text: "Bring me Dad's reading glasses if they're on the nightstand."
  tasks:
    - "bringing Bring dp | beneficiary=me | theme=Dad's reading glasses"
    - "check_state 're c | theme=they->Dad's reading glasses | location=on the nightstand"
- id: hcv-0295
  text: "Is Sam's bedroom door closed? If not, close it."
  tasks:
    - "check_state Is c | theme=Sam's bedroom door | state=closed"
    - "closing close dn | theme=it->Sam's bedroom door"
- id: hcv-0296
  text: "put Lucy's shoes on the rack"
  tasks:
    - "placing put s | theme=Lucy's shoes | goal=on the rack"
- id: hcv-0297
  text: "Grandpa came in with muddy boots. Could you bring the mat to the hallway?"
  tasks:
    - "bringing bring s | theme=the mat | goal=to the hallway"
- id: hcv-0298
  text: "The kids went out and left the tv on. Turn the tv off."
  tasks:
    - "switching Turn s | theme=the tv@2 | state=off"
- id: hcv-0299
  text: "Someone opened the freezer and forgot to close it. Close the freezer, please."
  tasks:
    - "closing Close s | theme=the freezer@2"
- id: hcv-0300
  text: "Should you spot my keys anywhere, drop them in the bowl by the door."
  tasks:
    - "searching spot c | theme=my keys"
    - "placing drop dp | theme=them->my keys | goal=in the bowl by the door"
- id: hcv-0301
  text: "should you see the remote put it on the shelf"
  tasks:
    - "searching see c | theme=the remote"
    - "placing put dp | theme=it->the remote | goal=on the shelf"
- id: hcv-0302
  text: "Mum's coming over later. Could you open the front gate and switch on the porch light?"
  tasks:
    - "opening open s | theme=the front gate"
    - "switching switch s | state=on | theme=the porch light"
- id: hcv-0303
  text: "I'm cold. Could you close the living room window, and if the heater is off, turn it on?"
  tasks:
    - "closing close s | theme=the living room window"
    - "check_state is c | theme=the heater | state=off"
    - "switching turn dp | theme=it->the heater | state=on"
- id: hcv-0304
  text: "Turn the radio down and meet me in the garage."
  tasks:
    - "switching Turn s | theme=the radio | state=down"
    - "motion meet s | goal=in the garage"
  note: "'meet me somewhere' is going there"
- id: hcv-0305
  text: "come join me on the balcony"
  tasks:
    - "motion come s"
    - "motion join s | goal=on the balcony"
- id: hcv-0306
  text: "If the kettle has boiled, pour... no, just switch it off and meet me in the study."
  tasks:
    - "check_state boiled c | theme=the kettle"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "motion meet dp | goal=in the study"
- id: hcv-0307
  text: "Can you join us in the dining room once the oven is off?"
  tasks:
    - "motion join dp | goal=in the dining room"
    - "check_state is c | theme=the oven | state=off"
- id: hcv-0308
  text: "Grab the umbrella from the hall and meet Tom at the front door."
  tasks:
    - "taking Grab s | theme=the umbrella | source=from the hall"
    - "motion meet s | goal=at the front door"
- id: hcv-0309
  text: "If the front door is locked, unlock it and let the cat in."
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "opening unlock dp | theme=it->the front door"
  note: "'let the cat in' is no task the robot has"
- id: hcv-0310
  text: "if the front door is locked unlock it please"
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "opening unlock dp | theme=it->the front door"
- id: hcv-0311
  text: "Go to the hallway. If the front door is locked, open it for the plumber."
  tasks:
    - "motion Go s | goal=to the hallway"
    - "check_state is c | theme=the front door | state=locked"
    - "opening open dp | theme=it->the front door"
- id: hcv-0312
  text: "If the front door is still locked when you get there, unlock it, otherwise close it properly."
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "opening unlock dp | theme=it->the front door"
    - "closing close dn | theme=it->the front door"
- id: hcv-0313
  text: "Unlock the front door if it is locked, then come back to the kitchen."
  tasks:
    - "opening Unlock dp | theme=the front door"
    - "check_state is c | theme=it->the front door | state=locked"
    - "motion come s | goal=to the kitchen"
- id: hcv-0314
  text: "If the back door is locked, unlock it; if it isn't, shut it."
  tasks:
    - "check_state is c | theme=the back door | state=locked"
    - "opening unlock dp | theme=it->the back door"
    - "check_state is c | theme=it->the back door"
    - "closing shut dn | theme=it->the back door"
- id: hcv-0315
  text: "In case the front door is locked, unlock it before the guests arrive."
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "opening unlock dp | theme=it->the front door"
- id: hcv-0316
  text: "If the garage door is locked, please unlock it and bring me the drill from the shelf."
  tasks:
    - "check_state is c | theme=the garage door | state=locked"
    - "opening unlock dp | theme=it->the garage door"
    - "bringing bring dp | beneficiary=me | theme=the drill | source=from the shelf"
- id: hcv-0317
  text: "When the front door is locked, switch off the porch light."
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "switching switch dp | state=off | theme=the porch light"
- id: hcv-0318
  text: "the front door might be locked, if it is unlock it"
  tasks:
    - "check_state be c | theme=the front door | state=locked"
    - "check_state is c | theme=it->the front door"
    - "opening unlock dp | theme=it->the front door"
- id: hcv-0319
  text: "If the front door is locked, unlock it. Then turn on the hallway light."
  tasks:
    - "check_state is c | theme=the front door | state=locked"
    - "opening unlock dp | theme=it->the front door"
    - "switching turn s | state=on | theme=the hallway light"
- id: hcv-0320
  text: "Is the front door locked? If it is, unlock it for me."
  tasks:
    - "check_state Is c | theme=the front door | state=locked"
    - "check_state is c | theme=it->the front door"
    - "opening unlock dp | theme=it->the front door"
