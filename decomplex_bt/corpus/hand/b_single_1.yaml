# Hand-written corpus B, part 1: single-task instructions, one or two per phrasing,
# covering all nine task types and the six core roles.
- id: hb-0001
  text: "Go to the kitchen and wait for me there."
  tasks:
    - "motion Go s | goal=to the kitchen"
- id: hb-0002
  text: "Head over to the bedroom please."
  tasks:
    - "motion Head s | goal=to the bedroom"
- id: hb-0003
  text: "Come here."
  tasks:
    - "motion Come s | goal=here"
- id: hb-0004
  text: "Turn left at the end of the hallway."
  tasks:
    - "motion Turn s | direction=left | location=at the end of the hallway"
- id: hb-0005
  text: "Could you move to the front door?"
  tasks:
    - "motion move s | goal=to the front door"
- id: hb-0006
  text: "walk into the hallway and wait there"
  tasks:
    - "motion walk s | goal=into the hallway"
  note: "waiting is not a task type"
- id: hb-0007
  text: "Robot, come over to the sofa, I want to show you something."
  tasks:
    - "motion come s | goal=to the sofa"
- id: hb-0008
  text: "Please go back to the living room."
  tasks:
    - "motion go s | goal=to the living room"
- id: hb-0009
  text: "Can you drive over to the bathroom for a second?"
  tasks:
    - "motion drive s | goal=to the bathroom"
- id: hb-0010
  text: "Turn all the way around."
  tasks:
    - "motion Turn s | angle=all the way around"
- id: hb-0011
  text: "Fetch me the remote."
  tasks:
    - "bringing Fetch s | beneficiary=me | theme=the remote"
- id: hb-0012
  text: "Could you get grandma her glasses?"
  tasks:
    - "bringing get s | beneficiary=grandma | theme=her glasses"
- id: hb-0013
  text: "Bring the towel to Anna."
  tasks:
    - "bringing Bring s | theme=the towel | beneficiary=to Anna"
- id: hb-0014
  text: "Hand me that book."
  tasks:
    - "bringing Hand s | beneficiary=me | theme=that book"
- id: hb-0015
  text: "Carry the laundry to the bathroom."
  tasks:
    - "bringing Carry s | theme=the laundry | goal=to the bathroom"
- id: hb-0016
  text: "can you bring me a glass of water?"
  tasks:
    - "bringing bring s | beneficiary=me | theme=a glass of water"
- id: hb-0017
  text: "Give Tom the keys, he is leaving soon."
  tasks:
    - "bringing Give s | beneficiary=Tom | theme=the keys"
- id: hb-0018
  text: "Take the apple to grandma in the bedroom."
  tasks:
    - "bringing Take s | theme=the apple | beneficiary=to grandma | location=in the bedroom"
  note: "take ... to a person is bringing, not taking"
- id: hb-0019
  text: "Deliver this notebook to Priya's desk."
  tasks:
    - "bringing Deliver s | theme=this notebook | goal=to Priya's desk"
- id: hb-0020
  text: "Would you mind bringing my phone from the sofa?"
  tasks:
    - "bringing bringing s | theme=my phone | source=from the sofa"
- id: hb-0021
  text: "Pick up the keys."
  tasks:
    - "taking Pick s | theme=the keys"
- id: hb-0022
  text: "Grab the mug off the table."
  tasks:
    - "taking Grab s | theme=the mug | source=off the table"
- id: hb-0023
  text: "Take the milk out of the fridge."
  tasks:
    - "taking Take s | theme=the milk | source=out of the fridge"
- id: hb-0024
  text: "please collect the dirty cups from the coffee table"
  tasks:
    - "taking collect s | theme=the dirty cups | source=from the coffee table"
- id: hb-0025
  text: "Can you pick the pen up from the desk?"
  tasks:
    - "taking pick s | theme=the pen | source=from the desk"
- id: hb-0026
  text: "Grab a water bottle."
  tasks:
    - "taking Grab s | theme=a water bottle"
- id: hb-0027
  text: "Take the towel from the bathroom shelf."
  tasks:
    - "taking Take s | theme=the towel | source=from the bathroom shelf"
- id: hb-0028
  text: "Pick that sock up off the floor, would you?"
  tasks:
    - "taking Pick s | theme=that sock | source=off the floor"
- id: hb-0029
  text: "Put the book back on the shelf."
  tasks:
    - "placing Put s | theme=the book | goal=on the shelf"
- id: hb-0030
  text: "Leave the keys on the shoe rack."
  tasks:
    - "placing Leave s | theme=the keys | goal=on the shoe rack"
- id: hb-0031
  text: "Set the mug down on the counter."
  tasks:
    - "placing Set s | theme=the mug | goal=on the counter"
- id: hb-0032
  text: "Drop the towel in the basket."
  tasks:
    - "placing Drop s | theme=the towel | goal=in the basket"
- id: hb-0033
  text: "Could you place the remote next to the tv?"
  tasks:
    - "placing place s | theme=the remote | goal=next to the tv"
- id: hb-0034
  text: "Put the milk in the fridge please."
  tasks:
    - "placing Put s | theme=the milk | goal=in the fridge"
- id: hb-0035
  text: "Please put my glasses on the nightstand."
  tasks:
    - "placing put s | theme=my glasses | goal=on the nightstand"
- id: hb-0036
  text: "Release the cup."
  tasks:
    - "placing Release s | theme=the cup"
- id: hb-0037
  text: "Put the apple in the fruit bowl on the kitchen table."
  tasks:
    - "placing Put s | theme=the apple | goal=in the fruit bowl on the kitchen table"
- id: hb-0038
  text: "find my phone"
  tasks:
    - "searching find s | theme=my phone"
- id: hb-0039
  text: "Look for the remote in the living room."
  tasks:
    - "searching Look s | theme=the remote | location=in the living room"
- id: hb-0040
  text: "Can you locate my glasses?"
  tasks:
    - "searching locate s | theme=my glasses"
- id: hb-0041
  text: "Search the drawer for a pen."
  tasks:
    - "searching Search s | location=the drawer | theme=a pen"
- id: hb-0042
  text: "Could you try to find the keys in the hallway?"
  tasks:
    - "searching find s | theme=the keys | location=in the hallway"
- id: hb-0043
  text: "Have a look around the bedroom for Tom's wallet."
  tasks:
    - "searching look s | location=around the bedroom | theme=Tom's wallet"
- id: hb-0044
  text: "Check the cupboard for some biscuits."
  tasks:
    - "searching Check s | location=the cupboard | theme=some biscuits"
  note: "check (for) is searching"
- id: hb-0045
  text: "Please look for grandma's pills."
  tasks:
    - "searching look s | theme=grandma's pills"
- id: hb-0046
  text: "Hunt for the tv remote on the couch."
  tasks:
    - "searching Hunt s | theme=the tv remote | location=on the couch"
- id: hb-0047
  text: "Check whether the tv is on."
  tasks:
    - "check_state Check s | theme=the tv | state=on"
- id: hb-0048
  text: "See if the fridge is open."
  tasks:
    - "check_state See s | theme=the fridge | state=open"
- id: hb-0049
  text: "Is the kettle hot?"
  tasks:
    - "check_state Is s | theme=the kettle | state=hot"
- id: hb-0050
  text: "Can you verify that the cupboard is closed?"
  tasks:
    - "check_state verify s | theme=the cupboard | state=closed"
- id: hb-0051
  text: "Check if the lamp in the bedroom is still on."
  tasks:
    - "check_state Check s | theme=the lamp | location=in the bedroom | state=on"
- id: hb-0052
  text: "Is my laptop on the desk?"
  tasks:
    - "check_state Is s | theme=my laptop | location=on the desk"
- id: hb-0053
  text: "Could you see whether the coffee is still hot?"
  tasks:
    - "check_state see s | theme=the coffee | state=hot"
- id: hb-0054
  text: "Is the bathroom cabinet open?"
  tasks:
    - "check_state Is s | theme=the bathroom cabinet | state=open"
- id: hb-0055
  text: "Turn off the lamp."
  tasks:
    - "switching Turn s | state=off | theme=the lamp"
- id: hb-0056
  text: "Switch the tv on."
  tasks:
    - "switching Switch s | theme=the tv | state=on"
- id: hb-0057
  text: "Power up the laptop."
  tasks:
    - "switching Power s | state=up | theme=the laptop"
- id: hb-0058
  text: "Start the kettle."
  tasks:
    - "switching Start s | theme=the kettle"
- id: hb-0059
  text: "Stop the fan."
  tasks:
    - "switching Stop s | theme=the fan"
- id: hb-0060
  text: "Could you turn the radio off? It's way too loud."
  tasks:
    - "switching turn s | theme=the radio | state=off"
- id: hb-0061
  text: "Please switch off the light in the hallway."
  tasks:
    - "switching switch s | state=off | theme=the light | location=in the hallway"
- id: hb-0062
  text: "Turn the fan on in the bedroom."
  tasks:
    - "switching Turn s | theme=the fan | state=on | location=in the bedroom"
- id: hb-0063
  text: "Open the fridge."
  tasks:
    - "opening Open s | theme=the fridge"
- id: hb-0064
  text: "Could you open the front door?"
  tasks:
    - "opening open s | theme=the front door"
- id: hb-0065
  text: "Open up the wardrobe for me."
  tasks:
    - "opening Open s | theme=the wardrobe | beneficiary=for me"
- id: hb-0066
  text: "Would you mind opening the window?"
  tasks:
    - "opening opening s | theme=the window"
- id: hb-0067
  text: "Close the wardrobe."
  tasks:
    - "closing Close s | theme=the wardrobe"
- id: hb-0068
  text: "Shut the drawer."
  tasks:
    - "closing Shut s | theme=the drawer"
- id: hb-0069
  text: "please close the kitchen cupboard"
  tasks:
    - "closing close s | theme=the kitchen cupboard"
- id: hb-0070
  text: "Can you shut the front door behind Tom?"
  tasks:
    - "closing shut s | theme=the front door"
