# Hand-written corpus B, complex part 5: more opening, taking and motion inside
# longer instructions; restatements after dependents; multi-sentence context.
- id: hb-0281
  text: "Try to open the bathroom cabinet. If it opens, take out grandma's pills and bring them to her; if it does not, tell me."
  tasks:
    - "opening open c | theme=the bathroom cabinet"
    - "opening opens c | theme=it->the bathroom cabinet"
    - "taking take dp | theme=grandma's pills"
    - "bringing bring dp | theme=them->grandma's pills | beneficiary=to her"
  note: "'if it opens' restates the attempt and merges; telling is no task"
- id: hb-0282
  text: "Walk to the hallway, pick up the umbrella from the shoe rack and bring it to Luis at the front door."
  tasks:
    - "motion Walk s | goal=to the hallway"
    - "taking pick s | theme=the umbrella | source=from the shoe rack"
    - "bringing bring s | theme=it->the umbrella | beneficiary=to Luis | location=at the front door"
- id: hb-0283
  text: "Come to the kitchen. If the fridge is open, close it; otherwise open it and take out the butter."
  tasks:
    - "motion Come s | goal=to the kitchen"
    - "check_state is c | theme=the fridge | state=open"
    - "closing close dp | theme=it->the fridge"
    - "opening open dn | theme=it@2->the fridge"
    - "taking take dn | theme=the butter"
  note: "two tasks in the otherwise branch"
- id: hb-0284
  text: "Go into the bedroom, open the wardrobe, get my grey jumper and bring it to me. If it is not in the wardrobe, look in the bedroom drawer."
  tasks:
    - "motion Go s | goal=into the bedroom"
    - "opening open s | theme=the wardrobe"
    - "taking get dp | theme=my grey jumper"
    - "bringing bring dp | theme=it->my grey jumper | beneficiary=to me"
    - "check_state is c | theme=it@2->my grey jumper | location=in the wardrobe"
    - "searching look dn | location=in the bedroom drawer"
  note: "the condition of the taking and bringing comes in the next sentence"
- id: hb-0285
  text: "Turn right at the end of the hallway and go into the bathroom. Then check whether the light is still on."
  tasks:
    - "motion Turn s | direction=right | location=at the end of the hallway"
    - "motion go s | goal=into the bathroom"
    - "check_state check s | theme=the light | state=on"
  note: "a check with no branch is sequential"
- id: hb-0286
  text: "Could you take the laundry out of the basket and put it in the wardrobe? Leave the socks on the bed, though."
  tasks:
    - "taking take s | theme=the laundry | source=out of the basket"
    - "placing put s | theme=it->the laundry | goal=in the wardrobe"
    - "placing Leave s | theme=the socks | goal=on the bed"
- id: hb-0287
  text: "If Anna asks for me, tell her I am in the garden."
  tasks: []
  note: "a condition on a person and a message: no task type"
- id: hb-0288
  text: "Tom is coming home at six. The front door sticks sometimes, so he might be a bit late getting in."
  tasks: []
  note: "context only; the hedge is about a person, with nothing depending on it"
- id: hb-0289
  text: "Grab the apple from the counter, unless it is bruised, in which case take one from the fruit bowl."
  tasks:
    - "taking Grab dn | theme=the apple | source=from the counter"
    - "check_state is c | theme=it->the apple | state=bruised"
    - "taking take dp | theme=one->the apple | source=from the fruit bowl"
  note: "'in which case' opens the positive branch of the unless-condition"
- id: hb-0290
  text: "Go to the bathroom and look for grandma's glasses in the cabinet. If you find them, take them to her; if you cannot, come back here."
  tasks:
    - "motion Go s | goal=to the bathroom"
    - "searching look c | theme=grandma's glasses | location=in the cabinet"
    - "searching find c | theme=them->grandma's glasses"
    - "bringing take dp | theme=them@2->grandma's glasses | beneficiary=to her"
    - "motion come dn | goal=here"
- id: hb-0291
  text: "Is the radio on in the kitchen? Switch it off if it is, I am on a call."
  tasks:
    - "check_state Is c | theme=the radio | state=on | location=in the kitchen"
    - "switching Switch dp | theme=it->the radio | state=off"
    - "check_state is c | theme=it@2->the radio"
- id: hb-0292
  text: "Open the front door, go out to the porch, grab the parcel, bring it into the hallway and close the door behind you."
  tasks:
    - "opening Open s | theme=the front door"
    - "motion go s | goal=to the porch"
    - "taking grab s | theme=the parcel"
    - "bringing bring s | theme=it->the parcel | goal=into the hallway"
    - "closing close s | theme=the door"
- id: hb-0293
  text: "Check if the bedroom window is open. If it is, close it. If it is not, open it a little, grandma wants fresh air."
  tasks:
    - "check_state Check c | theme=the bedroom window | state=open"
    - "check_state is@2 c | theme=it->the bedroom window"
    - "closing close dp | theme=it@2->the bedroom window"
    - "check_state is c | theme=it@3->the bedroom window"
    - "opening open dn | theme=it@4->the bedroom window"
  note: "both restatements merge; 'grandma wants fresh air' is a reason, not a request"
- id: hb-0294
  text: "Not you, Tom. Robot, please switch on the hallway light."
  tasks:
    - "switching switch s | state=on | theme=the hallway light"
- id: hb-0295
  text: "Move to the living room and wait by the sofa until Anna comes back, then follow her to the kitchen."
  tasks:
    - "motion Move s | goal=to the living room"
    - "motion follow s | goal=to the kitchen"
  note: "waiting is not a task; 'until' is timing"
- id: hb-0296
  text: "Put the book on the shelf if there is space; if there is not, leave it on the coffee table."
  tasks:
    - "placing Put dp | theme=the book | goal=on the shelf"
    - "check_state is c | theme=space"
    - "check_state is c"
    - "placing leave dn | theme=it->the book | goal=on the coffee table"
  note: "'if there is not' restates and merges"
- id: hb-0297
  text: "Can you see whether Luis left his laptop on? If he did, shut it down for him."
  tasks:
    - "check_state see c | theme=his laptop | state=on"
    - "switching shut dp | theme=it->his laptop | state=down | beneficiary=for him"
  note: "'if he did' is a bare restatement like 'if so': no task"
- id: hb-0298
  text: "When grandma wakes up, open the curtains and bring her a cup of tea."
  tasks:
    - "check_state wakes c | theme=grandma"
    - "opening open dp | theme=the curtains"
    - "bringing bring dp | beneficiary=her->grandma | theme=a cup of tea"
- id: hb-0299
  text: "Take the keys from the shoe rack and give them to Priya unless she is already gone."
  tasks:
    - "taking Take dn | theme=the keys | source=from the shoe rack"
    - "bringing give dn | theme=them->the keys | beneficiary=to Priya"
    - "check_state is c | theme=she | state=gone"
- id: hb-0300
  text: "Look in the living room for Anna's scarf and hang it in the wardrobe when you find it."
  tasks:
    - "searching Look c | location=in the living room | theme=Anna's scarf"
    - "placing hang dp | theme=it->Anna's scarf | goal=in the wardrobe"
    - "searching find c | theme=it@2->Anna's scarf"
  note: "'when you find it' after its dependent restates the search and merges"
