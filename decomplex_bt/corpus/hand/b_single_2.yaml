# Hand-written corpus B, part 2: single tasks asked politely, indirectly, as
# statements or questions, and utterances that carry no task at all.
- id: hb-0071
  text: "I need my glasses."
  tasks:
    - "bringing need s | beneficiary=I | theme=my glasses"
  note: "a statement that is a request"
- id: hb-0072
  text: "I'd love a cup of coffee."
  tasks:
    - "bringing love s | beneficiary=I | theme=a cup of coffee"
  note: "a statement that is a request"
- id: hb-0073
  text: "It would be great if you could turn on the fan."
  tasks:
    - "switching turn s | state=on | theme=the fan"
  note: "indirect request; the if-clause is politeness, not a condition"
- id: hb-0074
  text: "I'd like you to close the bedroom drawer."
  tasks:
    - "closing close s | theme=the bedroom drawer"
- id: hb-0075
  text: "Would you mind taking the rubbish out to the bin?"
  tasks:
    - "bringing taking s | theme=the rubbish | goal=to the bin"
- id: hb-0076
  text: "Mom wants her reading glasses."
  tasks:
    - "bringing wants s | beneficiary=Mom | theme=her reading glasses"
  note: "a third-person wish read as a bringing request"
- id: hb-0077
  text: "Anna could use a towel."
  tasks:
    - "bringing use s | beneficiary=Anna | theme=a towel"
- id: hb-0078
  text: "Do you think you could find the tv remote for me?"
  tasks:
    - "searching find s | theme=the tv remote | beneficiary=for me"
- id: hb-0079
  text: "Can you help me find my keys?"
  tasks:
    - "searching find s | theme=my keys"
- id: hb-0080
  text: "Hey, any chance you could switch the kettle on?"
  tasks:
    - "switching switch s | theme=the kettle | state=on"
- id: hb-0081
  text: "Please get me some juice from the fridge."
  tasks:
    - "bringing get s | beneficiary=me | theme=some juice | source=from the fridge"
- id: hb-0082
  text: "I'm thirsty, bring me a bottle of water."
  tasks:
    - "bringing bring s | beneficiary=me | theme=a bottle of water"
- id: hb-0083
  text: "Tom needs his phone from the sofa."
  tasks:
    - "bringing needs s | beneficiary=Tom | theme=his phone | source=from the sofa"
- id: hb-0084
  text: "Can you please take my medicine to me?"
  tasks:
    - "bringing take s | theme=my medicine | beneficiary=to me"
- id: hb-0085
  text: "Luis wants the notebook that is on my desk."
  tasks:
    - "bringing wants s | beneficiary=Luis | theme=the notebook | location=on my desk"
  note: "'is' inside a relative clause is not a check"
- id: hb-0086
  text: "Could you possibly pick up the red mug?"
  tasks:
    - "taking pick s | theme=the red mug"
- id: hb-0087
  text: "Would you grab the book from the bookshelf?"
  tasks:
    - "taking grab s | theme=the book | source=from the bookshelf"
- id: hb-0088
  text: "Put the water bottle on the counter, thanks."
  tasks:
    - "placing Put s | theme=the water bottle | goal=on the counter"
- id: hb-0089
  text: "I'd appreciate it if you hung the towel in the bathroom."
  tasks:
    - "placing hung s | theme=the towel | goal=in the bathroom"
- id: hb-0090
  text: "Is the front door locked?"
  tasks:
    - "check_state Is s | theme=the front door | state=locked"
- id: hb-0091
  text: "Are the lights still on downstairs?"
  tasks:
    - "check_state Are s | theme=the lights | state=on | location=downstairs"
- id: hb-0092
  text: "Could you go and see whether grandma is awake?"
  tasks:
    - "motion go s"
    - "check_state see s | theme=grandma | state=awake"
  note: "'go and see': a motion with no stated goal, then the check"
- id: hb-0093
  text: "Can you tell me if the fridge is empty?"
  tasks:
    - "check_state is s | theme=the fridge | state=empty"
  note: "'tell me if' asks a question; the copula is the check"
- id: hb-0094
  text: "Check that the wardrobe is shut."
  tasks:
    - "check_state Check s | theme=the wardrobe | state=shut"
- id: hb-0095
  text: "Kill the lights, please."
  tasks:
    - "switching Kill s | theme=the lights"
- id: hb-0096
  text: "Shut down the laptop on the desk."
  tasks:
    - "switching Shut s | state=down | theme=the laptop | location=on the desk"
  note: "shut down is switching, not closing"
- id: hb-0097
  text: "Can you put the tv on for grandma?"
  tasks:
    - "switching put s | theme=the tv | state=on | beneficiary=for grandma"
  note: "put ... on an appliance is switching"
- id: hb-0098
  text: "The fan is too loud, can you switch it off?"
  tasks:
    - "switching switch s | theme=it | state=off"
- id: hb-0099
  text: "Crack open the window a little, it's stuffy in here."
  tasks:
    - "opening open s | theme=the window"
- id: hb-0100
  text: "Could you unlock and open the front door for Priya?"
  tasks:
    - "opening open s | theme=the front door | beneficiary=for Priya"
  note: "unlocking is not a task type"
- id: hb-0101
  text: "Please close the fridge door, it keeps beeping."
  tasks:
    - "closing close s | theme=the fridge door"
- id: hb-0102
  text: "Somebody left the medicine cabinet open, could you shut it?"
  tasks:
    - "closing shut s | theme=it"
  note: "the context clause carries no task and no argument; 'it' is left unresolved"
- id: hb-0103
  text: "Get over here."
  tasks:
    - "motion Get s | goal=here"
- id: hb-0104
  text: "Go wait in the hallway for Tom."
  tasks:
    - "motion Go s | goal=in the hallway"
- id: hb-0105
  text: "Scoot over to the right a little."
  tasks:
    - "motion Scoot s | direction=to the right"
- id: hb-0106
  text: "Follow me into the kitchen."
  tasks:
    - "motion Follow s | goal=into the kitchen"
- id: hb-0107
  text: "Can you come to the bathroom? I need help."
  tasks:
    - "motion come s | goal=to the bathroom"
- id: hb-0108
  text: "Please look around the kitchen for the apple."
  tasks:
    - "searching look s | location=around the kitchen | theme=the apple"
- id: hb-0109
  text: "Have you seen my notebook anywhere?"
  tasks:
    - "searching seen s | theme=my notebook"
  note: "a question that asks the robot to find the notebook"
- id: hb-0110
  text: "Toss the towel into the laundry basket."
  tasks:
    - "placing Toss s | theme=the towel | goal=into the laundry basket"
- id: hb-0111
  text: "Stick the milk back in the fridge."
  tasks:
    - "placing Stick s | theme=the milk | goal=in the fridge"
- id: hb-0112
  text: "Pass me the remote control."
  tasks:
    - "bringing Pass s | beneficiary=me | theme=the remote control"
- id: hb-0113
  text: "Thanks, that's all for now."
  tasks: []
  note: "no task"
- id: hb-0114
  text: "I left my keys in the car this morning."
  tasks: []
  note: "context only; 'left' is not placing"
- id: hb-0115
  text: "The kitchen is a mess today."
  tasks: []
  note: "context only; the copula is not a check"
- id: hb-0116
  text: "My sister is coming over later."
  tasks: []
  note: "context only"
- id: hb-0117
  text: "Good morning, robot!"
  tasks: []
- id: hb-0118
  text: "I already turned off the lamp."
  tasks: []
  note: "a switching verb in a report of what the user did"
- id: hb-0119
  text: "Tom always forgets to close the fridge."
  tasks: []
  note: "a task word in a complaint, not a request"
- id: hb-0120
  text: "Never mind, I found my phone."
  tasks: []
  note: "cancels; 'found' is not searching"
- id: hb-0121
  text: "Grandma put her glasses somewhere and now she can't remember where."
  tasks: []
  note: "context only"
- id: hb-0122
  text: "That was perfect, thank you."
  tasks: []
- id: hb-0123
  text: "We usually keep the milk in the fridge door."
  tasks: []
  note: "a habit, not a request"
- id: hb-0124
  text: "Anna brought the book back yesterday."
  tasks: []
  note: "past bringing, no request"
- id: hb-0125
  text: "The remote's batteries are almost dead."
  tasks: []
- id: hb-0126
  text: "What time is it?"
  tasks: []
  note: "a question the robot answers without acting on the home"
- id: hb-0127
  text: "I'm going to bed now, goodnight."
  tasks: []
  note: "the user's motion, not the robot's"
- id: hb-0128
  text: "Priya opened the window because it was hot."
  tasks: []
  note: "past opening by someone else; 'was hot' is not a check"
- id: hb-0129
  text: "Don't worry about the dishes."
  tasks: []
- id: hb-0130
  text: "Luis will pick up the groceries on his way home."
  tasks: []
  note: "someone else's future taking"
- id: hb-0131
  text: "Hmm, let me think for a moment."
  tasks: []
- id: hb-0132
  text: "The bedroom light has been flickering all week."
  tasks: []
- id: hb-0133
  text: "You did a great job cleaning the living room."
  tasks: []
- id: hb-0134
  text: "Mom is bringing dessert tonight."
  tasks: []
  note: "a bringing verb with a person as agent"
- id: hb-0135
  text: "Stop, that's enough."
  tasks: []
  note: "an interruption, not switching"
- id: hb-0136
  text: "I can never find anything in this house."
  tasks: []
  note: "a searching verb in a complaint"
- id: hb-0137
  text: "The fridge was open when I came home."
  tasks: []
  note: "past state report, not a condition"
- id: hb-0138
  text: "Tom and Anna are watching tv in the lounge."
  tasks: []
- id: hb-0139
  text: "Okay, go ahead."
  tasks: []
  note: "a go-ahead, not a motion"
- id: hb-0140
  text: "It's cold in the bathroom today."
  tasks: []
- id: hb-0141
  text: "How are you doing?"
  tasks: []
- id: hb-0142
  text: "I put the keys on the shoe rack so nobody loses them."
  tasks: []
  note: "the user's own placing"
