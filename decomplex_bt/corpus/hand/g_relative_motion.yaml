# Hand-written corpus G: relative motion (issue 13): direction, distance and angle
# arguments as people say them ("back up a little", "turn right", "move to your
# right", "spin around", "go forward one meter"), "come here" / "come to me" /
# "come over" (to the speaker), typos, fillers, no punctuation, mixed with other
# tasks and conditions. Conventions in docs/annotation.md, "Relative motion".
- id: hm-0001
  text: "back up a little"
  tasks:
    - "motion back s | distance=a little"
  note: "'back up': the verb says the direction, 'up' is a particle"
- id: hm-0002
  text: "turn right"
  tasks:
    - "motion turn s | direction=right"
- id: hm-0003
  text: "turn left pls"
  tasks:
    - "motion turn s | direction=left"
- id: hm-0004
  text: "move to your right"
  tasks:
    - "motion move s | direction=to your right"
- id: hm-0005
  text: "spin around"
  tasks:
    - "motion spin s | direction=around"
- id: hm-0006
  text: "go forward one meter"
  tasks:
    - "motion go s | direction=forward | distance=one meter"
- id: hm-0007
  text: "scoot over a bit"
  tasks:
    - "motion scoot s | distance=a bit"
  note: "'over' is a particle; no side is said"
- id: hm-0008
  text: "can you back up a bit"
  tasks:
    - "motion back s | distance=a bit"
- id: hm-0009
  text: "um back up a little bit please"
  tasks:
    - "motion back s | distance=a little bit"
- id: hm-0010
  text: "robot turn around"
  tasks:
    - "motion turn s | direction=around"
- id: hm-0011
  text: "ok now turn around"
  tasks:
    - "motion turn s | direction=around"
- id: hm-0012
  text: "trun left"
  tasks:
    - "motion trun s | direction=left"
  note: "typo at the lexical unit"
- id: hm-0013
  text: "tunr right 90 degrees"
  tasks:
    - "motion tunr s | direction=right | angle=90 degrees"
- id: hm-0014
  text: "turn 90 degrees to the left"
  tasks:
    - "motion turn s | angle=90 degrees | direction=to the left"
- id: hm-0015
  text: "rotate 45 degrees to your right"
  tasks:
    - "motion rotate s | angle=45 degrees | direction=to your right"
- id: hm-0016
  text: "turn all the way around please"
  tasks:
    - "motion turn s | angle=all the way around"
- id: hm-0017
  text: "spin all the way around"
  tasks:
    - "motion spin s | angle=all the way around"
- id: hm-0018
  text: "go forward two meters"
  tasks:
    - "motion go s | direction=forward | distance=two meters"
- id: hm-0019
  text: "go forwards 2 meters"
  tasks:
    - "motion go s | direction=forwards | distance=2 meters"
- id: hm-0020
  text: "move forward 1 meter"
  tasks:
    - "motion move s | direction=forward | distance=1 meter"
- id: hm-0021
  text: "drive forward three metres"
  tasks:
    - "motion drive s | direction=forward | distance=three metres"
- id: hm-0022
  text: "move back two steps"
  tasks:
    - "motion move s | direction=back | distance=two steps"
- id: hm-0023
  text: "step back"
  tasks:
    - "motion step s | direction=back"
- id: hm-0024
  text: "step to the left"
  tasks:
    - "motion step s | direction=to the left"
- id: hm-0025
  text: "step forward"
  tasks:
    - "motion step s | direction=forward"
- id: hm-0026
  text: "take one step back"
  tasks:
    - "motion take s | distance=one step | direction=back"
  note: "'take a step': take is the motion's lexical unit"
- id: hm-0027
  text: "go back a little"
  tasks:
    - "motion go s | direction=back | distance=a little"
- id: hm-0028
  text: "move a little to the left"
  tasks:
    - "motion move s | distance=a little | direction=to the left"
- id: hm-0029
  text: "move a bit to the right"
  tasks:
    - "motion move s | distance=a bit | direction=to the right"
- id: hm-0030
  text: "scoot to the left a bit"
  tasks:
    - "motion scoot s | direction=to the left | distance=a bit"
- id: hm-0031
  text: "scoot over to your left"
  tasks:
    - "motion scoot s | direction=to your left"
- id: hm-0032
  text: "hey buddy scoot over a little"
  tasks:
    - "motion scoot s | distance=a little"
- id: hm-0033
  text: "move over to the right a little"
  tasks:
    - "motion move s | direction=to the right | distance=a little"
- id: hm-0034
  text: "go straight ahead one meter"
  tasks:
    - "motion go s | direction=straight ahead | distance=one meter"
- id: hm-0035
  text: "drive straight for two meters"
  tasks:
    - "motion drive s | direction=straight | distance=two meters"
- id: hm-0036
  text: "roll forward half a meter"
  tasks:
    - "motion roll s | direction=forward | distance=half a meter"
- id: hm-0037
  text: "move back 50 centimeters"
  tasks:
    - "motion move s | direction=back | distance=50 centimeters"
- id: hm-0038
  text: "back up 30 cm"
  tasks:
    - "motion back s | distance=30 cm"
- id: hm-0039
  text: "reverse a little"
  tasks:
    - "motion reverse s | distance=a little"
- id: hm-0040
  text: "reverse one meter"
  tasks:
    - "motion reverse s | distance=one meter"
- id: hm-0041
  text: "go backwards a bit"
  tasks:
    - "motion go s | direction=backwards | distance=a bit"
- id: hm-0042
  text: "move backwards two meters"
  tasks:
    - "motion move s | direction=backwards | distance=two meters"
- id: hm-0043
  text: "face the other way"
  tasks:
    - "motion face s | direction=the other way"
- id: hm-0044
  text: "turn to your left"
  tasks:
    - "motion turn s | direction=to your left"
- id: hm-0045
  text: "turn towards the right"
  tasks:
    - "motion turn s | direction=towards the right"
- id: hm-0046
  text: "turn right a bit"
  tasks:
    - "motion turn s | direction=right | angle=a bit"
  note: "'a bit' after a turn is an angle"
- id: hm-0047
  text: "turn left a little"
  tasks:
    - "motion turn s | direction=left | angle=a little"
- id: hm-0048
  text: "turn a little to the right"
  tasks:
    - "motion turn s | angle=a little | direction=to the right"
- id: hm-0049
  text: "do a 180"
  tasks:
    - "motion do s | angle=a 180"
- id: hm-0050
  text: "do a full turn"
  tasks:
    - "motion do s | angle=a full turn"
- id: hm-0051
  text: "turn a quarter turn left"
  tasks:
    - "motion turn s | angle=a quarter turn | direction=left"
- id: hm-0052
  text: "make a u turn"
  tasks:
    - "motion make s | angle=a u turn"
- id: hm-0053
  text: "turn 180 degrees"
  tasks:
    - "motion turn s | angle=180 degrees"
- id: hm-0054
  text: "rotate 360 degrees"
  tasks:
    - "motion rotate s | angle=360 degrees"
- id: hm-0055
  text: "spin 90 degrees right"
  tasks:
    - "motion spin s | angle=90 degrees | direction=right"
- id: hm-0056
  text: "turn left 30 degrees"
  tasks:
    - "motion turn s | direction=left | angle=30 degrees"
- id: hm-0057
  text: "pivot to the right"
  tasks:
    - "motion pivot s | direction=to the right"
- id: hm-0058
  text: "please move forward"
  tasks:
    - "motion move s | direction=forward"
- id: hm-0059
  text: "go ahead a couple of meters"
  tasks:
    - "motion go s | direction=ahead | distance=a couple of meters"
- id: hm-0060
  text: "move forward a few steps"
  tasks:
    - "motion move s | direction=forward | distance=a few steps"
- id: hm-0061
  text: "move up a bit"
  tasks:
    - "motion move s | direction=up | distance=a bit"
  note: "'move up': forward"
- id: hm-0062
  text: "inch forward"
  tasks:
    - "motion inch s | direction=forward"
- id: hm-0063
  text: "inch back a tiny bit"
  tasks:
    - "motion inch s | direction=back | distance=a tiny bit"
- id: hm-0064
  text: "come forward a little"
  tasks:
    - "motion come s | direction=forward | distance=a little"
- id: hm-0065
  text: "go left"
  tasks:
    - "motion go s | direction=left"
- id: hm-0066
  text: "go right two meters"
  tasks:
    - "motion go s | direction=right | distance=two meters"
- id: hm-0067
  text: "so um can you like move a little bit to the left"
  tasks:
    - "motion move s | distance=a little bit | direction=to the left"
- id: hm-0068
  text: "uh robot turn turn right"
  tasks:
    - "motion turn@2 s | direction=right"
  note: "repeated word: the second turn carries the task"
- id: hm-0069
  text: "could you please turn around for me"
  tasks:
    - "motion turn s | direction=around | beneficiary=for me"
- id: hm-0070
  text: "back off a bit"
  tasks:
    - "motion back s | distance=a bit"
- id: hm-0071
  text: "get back a step"
  tasks:
    - "motion get s | direction=back | distance=a step"
- id: hm-0072
  text: "move one step to your right"
  tasks:
    - "motion move s | distance=one step | direction=to your right"
- id: hm-0073
  text: "shift a little to the left"
  tasks:
    - "motion shift s | distance=a little | direction=to the left"
- id: hm-0074
  text: "move 2m forward"
  tasks:
    - "motion move s | distance=2m | direction=forward"
- id: hm-0075
  text: "drive back 1.5 meters"
  tasks:
    - "motion drive s | direction=back | distance=1.5 meters"
- id: hm-0076
  text: "go forward like a meter or so"
  tasks:
    - "motion go s | direction=forward | distance=a meter"
- id: hm-0077
  text: "turn around plz"
  tasks:
    - "motion turn s | direction=around"
- id: hm-0078
  text: "turn arround"
  tasks:
    - "motion turn s | direction=arround"
  note: "typo in the direction"
- id: hm-0079
  text: "go foward one meter"
  tasks:
    - "motion go s | direction=foward | distance=one meter"
  note: "typo"
- id: hm-0080
  text: "move to ur left"
  tasks:
    - "motion move s | direction=to ur left"
- id: hm-0081
  text: "back up abit"
  tasks:
    - "motion back s | distance=abit"
  note: "typo: 'abit'"
- id: hm-0082
  text: "turn rigth"
  tasks:
    - "motion turn s | direction=rigth"
  note: "typo"
- id: hm-0083
  text: "come here robot"
  tasks:
    - "motion come s | goal=here"
- id: hm-0084
  text: "come to me"
  tasks:
    - "motion come s | goal=to me"
- id: hm-0085
  text: "come over"
  tasks:
    - "motion come s"
  note: "come with no place: to the speaker"
- id: hm-0086
  text: "come over here pls"
  tasks:
    - "motion come s | goal=here"
- id: hm-0087
  text: "robot come here"
  tasks:
    - "motion come s | goal=here"
- id: hm-0088
  text: "hey can you come to me"
  tasks:
    - "motion come s | goal=to me"
- id: hm-0089
  text: "cmoe here"
  tasks:
    - "motion cmoe s | goal=here"
  note: "typo at the lexical unit"
- id: hm-0090
  text: "come over to me please"
  tasks:
    - "motion come s | goal=to me"
- id: hm-0091
  text: "come here real quick"
  tasks:
    - "motion come s | goal=here"
- id: hm-0092
  text: "turn around and come here"
  tasks:
    - "motion turn s | direction=around"
    - "motion come s | goal=here"
- id: hm-0093
  text: "turn left and go forward two meters"
  tasks:
    - "motion turn s | direction=left"
    - "motion go s | direction=forward | distance=two meters"
- id: hm-0094
  text: "back up a little and then turn right"
  tasks:
    - "motion back s | distance=a little"
    - "motion turn s | direction=right"
- id: hm-0095
  text: "go forward one meter then turn left"
  tasks:
    - "motion go s | direction=forward | distance=one meter"
    - "motion turn s | direction=left"
- id: hm-0096
  text: "turn right go forward a bit then turn around"
  tasks:
    - "motion turn s | direction=right"
    - "motion go s | direction=forward | distance=a bit"
    - "motion turn s | direction=around"
- id: hm-0097
  text: "spin around and back up"
  tasks:
    - "motion spin s | direction=around"
    - "motion back s"
- id: hm-0098
  text: "move back a bit and come to me"
  tasks:
    - "motion move s | direction=back | distance=a bit"
    - "motion come s | goal=to me"
- id: hm-0099
  text: "scoot over a little then come here"
  tasks:
    - "motion scoot s | distance=a little"
    - "motion come s | goal=here"
- id: hm-0100
  text: "turn 90 degrees left and drive forward one meter"
  tasks:
    - "motion turn s | angle=90 degrees | direction=left"
    - "motion drive s | direction=forward | distance=one meter"
- id: hm-0101
  text: "step forward two steps and turn around"
  tasks:
    - "motion step s | direction=forward | distance=two steps"
    - "motion turn s | direction=around"
- id: hm-0102
  text: "go to the kitchen and turn left"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "motion turn s | direction=left"
- id: hm-0103
  text: "bring me the remote and then back up a bit"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the remote"
    - "motion back s | distance=a bit"
- id: hm-0104
  text: "turn around and switch off the lamp"
  tasks:
    - "motion turn s | direction=around"
    - "switching switch s | state=off | theme=the lamp"
- id: hm-0105
  text: "switch on the tv then move back two meters"
  tasks:
    - "switching switch s | state=on | theme=the tv"
    - "motion move s | direction=back | distance=two meters"
- id: hm-0106
  text: "open the fridge and back up a little"
  tasks:
    - "opening open s | theme=the fridge"
    - "motion back s | distance=a little"
- id: hm-0107
  text: "close the wardrobe then turn right"
  tasks:
    - "closing close s | theme=the wardrobe"
    - "motion turn s | direction=right"
- id: hm-0108
  text: "go to the bedroom turn around and come back here"
  tasks:
    - "motion go s | goal=to the bedroom"
    - "motion turn s | direction=around"
    - "motion come s | goal=here"
- id: hm-0109
  text: "pick up the mug and turn left"
  tasks:
    - "taking pick s | theme=the mug"
    - "motion turn s | direction=left"
- id: hm-0110
  text: "put the book on the desk and then step back"
  tasks:
    - "placing put s | theme=the book | goal=on the desk"
    - "motion step s | direction=back"
- id: hm-0111
  text: "fetch my glasses then come here"
  tasks:
    - "bringing fetch s | theme=my glasses"
    - "motion come s | goal=here"
- id: hm-0112
  text: "find the keys and then come to me"
  tasks:
    - "searching find s | theme=the keys"
    - "motion come s | goal=to me"
- id: hm-0113
  text: "move a bit to the left so i can open the drawer"
  tasks:
    - "motion move s | distance=a bit | direction=to the left"
  note: "'so i can open': what the speaker will do is context"
- id: hm-0114
  text: "grab the remote turn around and bring it to me"
  tasks:
    - "taking grab s | theme=the remote"
    - "motion turn s | direction=around"
    - "bringing bring s | theme=it->the remote | beneficiary=to me"
- id: hm-0115
  text: "um go to the living room and like scoot forward a little"
  tasks:
    - "motion go s | goal=to the living room"
    - "motion scoot s | direction=forward | distance=a little"
- id: hm-0116
  text: "turn off the radio and then come over here"
  tasks:
    - "switching turn s | state=off | theme=the radio"
    - "motion come s | goal=here"
- id: hm-0117
  text: "come here and bring me a glass of water"
  tasks:
    - "motion come s | goal=here"
    - "bringing bring s | beneficiary=me | theme=a glass of water"
- id: hm-0118
  text: "back up a little you are blocking the door"
  tasks:
    - "motion back s | distance=a little"
  note: "the reason is context"
- id: hm-0119
  text: "youre in the way move to your left"
  tasks:
    - "motion move s | direction=to your left"
- id: hm-0120
  text: "turn right at the end and go forward a meter"
  tasks:
    - "motion turn s | direction=right | location=at the end"
    - "motion go s | direction=forward | distance=a meter"
- id: hm-0121
  text: "go to the hallway then move forward 3 meters"
  tasks:
    - "motion go s | goal=to the hallway"
    - "motion move s | direction=forward | distance=3 meters"
- id: hm-0122
  text: "turn around and look for my phone"
  tasks:
    - "motion turn s | direction=around"
    - "searching look s | theme=my phone"
- id: hm-0123
  text: "if the door is open go forward two meters"
  tasks:
    - "check_state is c | theme=the door | state=open"
    - "motion go dp | direction=forward | distance=two meters"
- id: hm-0124
  text: "if the fridge is open back up a little"
  tasks:
    - "check_state is c | theme=the fridge | state=open"
    - "motion back dp | distance=a little"
- id: hm-0125
  text: "if the tv is on turn around"
  tasks:
    - "check_state is c | theme=the tv | state=on"
    - "motion turn dp | direction=around"
- id: hm-0126
  text: "turn left if the lamp is off"
  tasks:
    - "motion turn dp | direction=left"
    - "check_state is c | theme=the lamp | state=off"
- id: hm-0127
  text: "if you find the remote bring it to me otherwise turn around"
  tasks:
    - "searching find c | theme=the remote"
    - "bringing bring dp | theme=it->the remote | beneficiary=to me"
    - "motion turn dn | direction=around"
- id: hm-0128
  text: "if the window is closed move to your right otherwise come here"
  tasks:
    - "check_state is c | theme=the window | state=closed"
    - "motion move dp | direction=to your right"
    - "motion come dn | goal=here"
- id: hm-0129
  text: "if the drawer isn't open step back a bit"
  tasks:
    - "check_state is c | theme=the drawer | state=open"
    - "motion step dn | direction=back | distance=a bit"
- id: hm-0130
  text: "if the kettle is on switch it off and back up"
  tasks:
    - "check_state is c | theme=the kettle | state=on"
    - "switching switch dp | theme=it->the kettle | state=off"
    - "motion back dp"
- id: hm-0131
  text: "if the light is on in the hallway go forward a bit"
  tasks:
    - "check_state is c | theme=the light | state=on | location=in the hallway"
    - "motion go dp | direction=forward | distance=a bit"
- id: hm-0132
  text: "if the cupboard is open close it and then turn around"
  tasks:
    - "check_state is c | theme=the cupboard | state=open"
    - "closing close dp | theme=it->the cupboard"
    - "motion turn s | direction=around"
  note: "', and then' ends the branch: here without the comma"
- id: hm-0133
  text: "check if the oven is on and if it is move back two meters"
  tasks:
    - "check_state check c | theme=the oven | state=on"
    - "check_state is c | theme=it->the oven"
    - "motion move dp | direction=back | distance=two meters"
- id: hm-0134
  text: "if the fan is running turn it off if not turn right"
  tasks:
    - "check_state is c | theme=the fan | state=running"
    - "switching turn dp | theme=it->the fan | state=off"
    - "motion turn dn | direction=right"
- id: hm-0135
  text: "go forward one meter unless the door is closed"
  tasks:
    - "motion go dn | direction=forward | distance=one meter"
    - "check_state is c | theme=the door | state=closed"
- id: hm-0136
  text: "when the tv is off come here"
  tasks:
    - "check_state is c | theme=the tv | state=off"
    - "motion come dp | goal=here"
- id: hm-0137
  text: "if the mug is on the table turn left and go forward a bit"
  tasks:
    - "check_state is c | theme=the mug | location=on the table"
    - "motion turn dp | direction=left"
    - "motion go dp | direction=forward | distance=a bit"
- id: hm-0138
  text: "if the door is open move forward two meters otherwise spin around"
  tasks:
    - "check_state is c | theme=the door | state=open"
    - "motion move dp | direction=forward | distance=two meters"
    - "motion spin dn | direction=around"
- id: hm-0139
  text: "if there's milk in the fridge bring it to me if not just come here"
  tasks:
    - "check_state 's c | theme=milk | location=in the fridge"
    - "bringing bring dp | theme=it->milk | beneficiary=to me"
    - "motion come dn | goal=here"
- id: hm-0140
  text: "ok so turn left"
  tasks:
    - "motion turn s | direction=left"
- id: hm-0141
  text: "now go back one step"
  tasks:
    - "motion go s | direction=back | distance=one step"
- id: hm-0142
  text: "robot back up"
  tasks:
    - "motion back s"
- id: hm-0143
  text: "hey robot back up a bit youre too close"
  tasks:
    - "motion back s | distance=a bit"
- id: hm-0144
  text: "could u move forward like two meters"
  tasks:
    - "motion move s | direction=forward | distance=two meters"
- id: hm-0145
  text: "go forward go forward"
  tasks:
    - "motion go s | direction=forward"
    - "motion go s | direction=forward@2"
- id: hm-0146
  text: "turn right um no turn left"
  tasks:
    - "motion turn@2 s | direction=left"
  note: "self-correction: only the corrected turn"
- id: hm-0147
  text: "move 1 meter to the left"
  tasks:
    - "motion move s | distance=1 meter | direction=to the left"
- id: hm-0148
  text: "plese turn arond"
  tasks:
    - "motion turn s | direction=arond"
- id: hm-0149
  text: "drive forwad 2 meters"
  tasks:
    - "motion drive s | direction=forwad | distance=2 meters"
- id: hm-0150
  text: "can you turn to the right a little"
  tasks:
    - "motion turn s | direction=to the right | angle=a little"
- id: hm-0151
  text: "just spin around once"
  tasks:
    - "motion spin s | direction=around"
- id: hm-0152
  text: "rotate left"
  tasks:
    - "motion rotate s | direction=left"
- id: hm-0153
  text: "turn yourself around"
  tasks:
    - "motion turn s | direction=around"
- id: hm-0154
  text: "move backward a meter"
  tasks:
    - "motion move s | direction=backward | distance=a meter"
- id: hm-0155
  text: "walk forward five steps"
  tasks:
    - "motion walk s | direction=forward | distance=five steps"
- id: hm-0156
  text: "head left a bit"
  tasks:
    - "motion head s | direction=left | distance=a bit"
- id: hm-0157
  text: "go a bit further"
  tasks:
    - "motion go s | distance=a bit | direction=further"
- id: hm-0158
  text: "back up two feet"
  tasks:
    - "motion back s | distance=two feet"
- id: hm-0159
  text: "move forward ten centimeters"
  tasks:
    - "motion move s | direction=forward | distance=ten centimeters"
- id: hm-0160
  text: "sidestep to the right"
  tasks:
    - "motion sidestep s | direction=to the right"
- id: hm-0161
  text: "please go to the study and then back up a bit so you are not in the doorway"
  tasks:
    - "motion go s | goal=to the study"
    - "motion back s | distance=a bit"
- id: hm-0162
  text: "turn around and then go to the bathroom"
  tasks:
    - "motion turn s | direction=around"
    - "motion go s | goal=to the bathroom"
- id: hm-0163
  text: "move forward a little and switch on the lamp"
  tasks:
    - "motion move s | direction=forward | distance=a little"
    - "switching switch s | state=on | theme=the lamp"
- id: hm-0164
  text: "turn right and take the cup from the counter"
  tasks:
    - "motion turn s | direction=right"
    - "taking take s | theme=the cup | source=from the counter"
- id: hm-0165
  text: "so I was thinking could you back up like one meter and then turn left"
  tasks:
    - "motion back s | distance=one meter"
    - "motion turn s | direction=left"
- id: hm-0166
  text: "after you close the fridge move back a bit"
  tasks:
    - "closing close s | theme=the fridge"
    - "motion move s | direction=back | distance=a bit"
- id: hm-0167
  text: "come here and turn around"
  tasks:
    - "motion come s | goal=here"
    - "motion turn s | direction=around"
- id: hm-0168
  text: "move left a step then come over to me"
  tasks:
    - "motion move s | direction=left | distance=a step"
    - "motion come s | goal=to me"
