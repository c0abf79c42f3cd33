# Hand-written corpus B, complex part 2: long chains, several tasks per branch,
# questions and hedges as conditions, "if so", "else", "in case", names.
- id: hb-0181
  text: "Is the fridge open again? If so, shut it."
  tasks:
    - "check_state Is c | theme=the fridge | state=open"
    - "closing shut dp | theme=it->the fridge"
  note: "bare 'if so' carries no task"
- id: hb-0182
  text: "Fetch the water bottle from the counter. If it is empty, grab a juice from the fridge instead."
  tasks:
    - "bringing Fetch dn | theme=the water bottle | source=from the counter"
    - "check_state is c | theme=it->the water bottle | state=empty"
    - "taking grab dp | theme=a juice | source=from the fridge"
  note: "'instead' makes the first request the negative branch of a later condition"
- id: hb-0183
  text: "Go to the bedroom. If grandma is asleep, switch off the lamp and close the door; if she is awake, bring her the glasses from the nightstand."
  tasks:
    - "motion Go s | goal=to the bedroom"
    - "check_state is c | theme=grandma | state=asleep"
    - "switching switch dp | state=off | theme=the lamp"
    - "closing close dp | theme=the door"
    - "check_state is c | theme=she->grandma | state=awake"
    - "bringing bring dp | beneficiary=her->grandma | theme=the glasses | source=from the nightstand"
  note: "two conditions with different states: no merge; the close goes with the switch it follows, to the first condition"
- id: hb-0184
  text: "Put the milk back in the fridge unless Anna is still in the kitchen."
  tasks:
    - "placing Put dn | theme=the milk | goal=in the fridge"
    - "check_state is c | theme=Anna | location=in the kitchen"
  note: "unless after the dependent"
- id: hb-0185
  text: "Take the empty mugs from the coffee table to the kitchen, put them on the counter, and then wipe the table."
  tasks:
    - "bringing Take s | theme=the empty mugs | source=from the coffee table | goal=to the kitchen"
    - "placing put s | theme=them->the empty mugs | goal=on the counter"
  note: "wiping is not a task type"
- id: hb-0186
  text: "Please check the bathroom for my towel. If it is there, bring it to me; if it is not, look in the wardrobe."
  tasks:
    - "searching check c | location=the bathroom | theme=my towel"
    - "check_state is c | theme=it->my towel | location=there->the bathroom"
    - "bringing bring dp | theme=it@2->my towel | beneficiary=to me"
    - "check_state is c | theme=it@3->my towel"
    - "searching look dn | location=in the wardrobe"
  note: "the copula restatement is a check_state (a different type from the search, so it does not merge with it); 'if it is not' merges into it"
- id: hb-0187
  text: "When you find my phone, bring it to me."
  tasks:
    - "searching find c | theme=my phone"
    - "bringing bring dp | theme=it->my phone | beneficiary=to me"
- id: hb-0188
  text: "If you see Luis in the hallway, give him his keys."
  tasks:
    - "check_state see c | theme=Luis | location=in the hallway"
    - "bringing give dp | beneficiary=him->Luis | theme=his keys"
- id: hb-0189
  text: "Open the wardrobe, take out a clean shirt, lay it on the bed and close the wardrobe again."
  tasks:
    - "opening Open s | theme=the wardrobe"
    - "taking take s | theme=a clean shirt"
    - "placing lay s | theme=it->a clean shirt | goal=on the bed"
    - "closing close s | theme=the wardrobe"
- id: hb-0190
  text: "Turn off the tv, switch off the lamp too, and then come to the bedroom."
  tasks:
    - "switching Turn s | state=off | theme=the tv"
    - "switching switch s | state=off | theme=the lamp"
    - "motion come s | goal=to the bedroom"
- id: hb-0191
  text: "Can you bring me my pills? They should be in the bathroom cabinet. If they are not there, look on the kitchen counter."
  tasks:
    - "bringing bring dp | beneficiary=me | theme=my pills"
    - "check_state be c | theme=They->my pills | location=in the bathroom cabinet"
    - "check_state are c | theme=they->my pills | location=there->in the bathroom cabinet"
    - "searching look dn | location=on the kitchen counter"
  note: "hedge in its own sentence, restated with 'there' in the next; merges"
- id: hb-0192
  text: "If mom calls, tell her I am out shopping."
  tasks: []
  note: "a condition and a request the robot cannot carry out as any task type"
- id: hb-0193
  text: "Check whether the kitchen light is on, and if it is, switch it off; then go to the bedroom and turn on the fan."
  tasks:
    - "check_state Check c | theme=the kitchen light | state=on"
    - "check_state is@2 c | theme=it->the kitchen light"
    - "switching switch dp | theme=it@2->the kitchen light | state=off"
    - "motion go s | goal=to the bedroom"
    - "switching turn s | state=on@2 | theme=the fan"
- id: hb-0194
  text: "Put the keys on the shoe rack, and if Tom's wallet is on the sofa, put that there too."
  tasks:
    - "placing Put s | theme=the keys | goal=on the shoe rack"
    - "check_state is c | theme=Tom's wallet | location=on the sofa"
    - "placing put dp | theme=that->Tom's wallet | goal=there->on the shoe rack"
  note: "'that' and 'there' both refer back"
- id: hb-0195
  text: "Look for an apple in the kitchen. If you find one, put it in the fruit bowl and bring me the bowl."
  tasks:
    - "searching Look c | theme=an apple | location=in the kitchen"
    - "searching find c | theme=one->an apple"
    - "placing put dp | theme=it->an apple | goal=in the fruit bowl"
    - "bringing bring dp | beneficiary=me | theme=the bowl"
- id: hb-0196
  text: "Go to the hallway and check if the front door is locked. If it is not, close it and switch on the hallway light."
  tasks:
    - "motion Go s | goal=to the hallway"
    - "check_state check c | theme=the front door | state=locked"
    - "check_state is@2 c | theme=it->the front door"
    - "closing close dn | theme=it@2->the front door"
    - "switching switch dn | state=on | theme=the hallway light"
- id: hb-0197
  text: "Go to the kitchen, switch on the kettle, get a mug from the cupboard, put it next to the kettle and come back to the bedroom."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "switching switch s | state=on | theme=the kettle"
    - "taking get s | theme=a mug | source=from the cupboard"
    - "placing put s | theme=it->a mug | goal=next to the kettle"
    - "motion come s | goal=to the bedroom"
  note: "five-step chain; 'get X from Y' with nobody served is taking"
- id: hb-0198
  text: "Open the front door for Tom, take his coat, hang it in the wardrobe, close the wardrobe and then bring him a glass of water."
  tasks:
    - "opening Open s | theme=the front door | beneficiary=for Tom"
    - "taking take s | theme=his coat"
    - "placing hang s | theme=it->his coat | goal=in the wardrobe"
    - "closing close s | theme=the wardrobe"
    - "bringing bring s | beneficiary=him | theme=a glass of water"
- id: hb-0199
  text: "Go to the bedroom, turn off the fan, open the window, grab my laptop from the desk, bring it down to the living room, put it on the coffee table and switch it on."
  tasks:
    - "motion Go s | goal=to the bedroom"
    - "switching turn s | state=off | theme=the fan"
    - "opening open s | theme=the window"
    - "taking grab s | theme=my laptop | source=from the desk"
    - "bringing bring s | theme=it->my laptop | goal=to the living room"
    - "placing put s | theme=it->my laptop | goal=on the coffee table"
    - "switching switch s | theme=it->my laptop | state=on"
  note: "seven-step chain"
- id: hb-0200
  text: "Go to the kitchen and see if the coffee is still hot. If it is, bring me some; otherwise switch on the kettle."
  tasks:
    - "motion Go s | goal=to the kitchen"
    - "check_state see c | theme=the coffee | state=hot"
    - "check_state is@2 c | theme=it->the coffee"
    - "bringing bring dp | beneficiary=me | theme=some->the coffee"
    - "switching switch dn | state=on | theme=the kettle"
  note: "'some' stands for some of the coffee"
- id: hb-0201
  text: "Priya left her notebook on my desk. Could you take it to her in the lounge?"
  tasks:
    - "bringing take s | theme=it | beneficiary=to her | location=in the lounge"
  note: "the first sentence is context only, so 'it' has no antecedent argument"
- id: hb-0202
  text: "Grab the towel from the bathroom shelf and give it to Anna, unless there is already a towel in the shower."
  tasks:
    - "taking Grab dn | theme=the towel | source=from the bathroom shelf"
    - "bringing give dn | theme=it->the towel | beneficiary=to Anna"
    - "check_state is c | theme=a towel | location=in the shower"
  note: "unless governs both tasks; existential condition"
- id: hb-0203
  text: "If the remote is on the sofa, put it on the coffee table. If the keys are on the sofa too, hang them on the shoe rack."
  tasks:
    - "check_state is c | theme=the remote | location=on the sofa"
    - "placing put dp | theme=it->the remote | goal=on the coffee table"
    - "check_state are c | theme=the keys | location=on the sofa@2"
    - "placing hang dp | theme=them->the keys | goal=on the shoe rack"
  note: "two conditions with different themes: no merge"
- id: hb-0204
  text: "Find the laptop charger, it should be in the bedroom drawer, and plug it in next to the sofa."
  tasks:
    - "searching Find dp | theme=the laptop charger"
    - "check_state be c | theme=it->the laptop charger | location=in the bedroom drawer"
  note: "hedge in the middle of the sentence; plugging in is not a task type"
- id: hb-0205
  text: "Head to the bathroom and check if the cabinet is open. If it is, close it, and then come back."
  tasks:
    - "motion Head s | goal=to the bathroom"
    - "check_state check c | theme=the cabinet | state=open"
    - "check_state is@2 c | theme=it->the cabinet"
    - "closing close dp | theme=it@2->the cabinet"
    - "motion come s"
  note: "come back has no explicit goal"
- id: hb-0206
  text: "Bring me the red mug from the desk, and if it is dirty, take the other mug from the kitchen table."
  tasks:
    - "bringing Bring dn | beneficiary=me | theme=the red mug | source=from the desk"
    - "check_state is c | theme=it->the red mug | state=dirty"
    - "taking take dp | theme=the other mug | source=from the kitchen table"
  note: "the alternative makes the first request the negative branch"
- id: hb-0207
  text: "Could you search the lounge for the tv remote? If you cannot find it, just turn the tv on at the set."
  tasks:
    - "searching search c | location=the lounge | theme=the tv remote"
    - "searching find c | theme=it->the tv remote"
    - "switching turn dn | theme=the tv | state=on"
  note: "restated failure condition merges into the search"
- id: hb-0208
  text: "Unless Tom is still in the living room, turn off the tv and put the remote on the shelf."
  tasks:
    - "check_state is c | theme=Tom | location=in the living room"
    - "switching turn dn | state=off | theme=the tv"
    - "placing put dn | theme=the remote | goal=on the shelf"
  note: "unless first; it governs both tasks"
- id: hb-0209
  text: "If the light in the hallway is still on, turn it off. Then close the front door if it is open."
  tasks:
    - "check_state is c | theme=the light | location=in the hallway | state=on"
    - "switching turn dp | theme=it->the light | state=off"
    - "closing close dp | theme=the front door"
    - "check_state is c | theme=it@2->the front door | state=open"
  note: "each dependent attaches to the condition of its own sentence"
- id: hb-0210
  text: "Take grandma my glasses. She is in the bedroom, I think. If she is not there, leave them on the bedside table."
  tasks:
    - "bringing Take dp | beneficiary=grandma | theme=my glasses"
    - "check_state is c | theme=She->grandma | location=in the bedroom"
    - "check_state is c | theme=she->grandma | location=there->in the bedroom"
    - "placing leave dn | theme=them->my glasses | goal=on the bedside table"
  note: "hedge with a trailing 'I think'; restated with 'there' and merged"
