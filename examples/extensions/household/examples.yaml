# The household pack's example sentences, in the corpus' hand-file markup
# (decomplex_bt/corpus/README.md): they train the models with `decomplex-bt train --extra`.
# What the speaker will do ("until I come back") is context, no task.
- id: xh-0001
  text: "pour me a glass of water"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0002
  text: "Pour me a glass of water and then follow me"
  tasks:
    - "pouring Pour s | beneficiary=me | container=a glass | theme=water"
    - "following follow s | theme=me"
- id: xh-0003
  text: "could you pour me a glass of water please"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0004
  text: "pour a glass of water"
  tasks:
    - "pouring pour s | container=a glass | theme=water"
- id: xh-0005
  text: "pour some water into the glass"
  tasks:
    - "pouring pour s | theme=some water | container=the glass"
- id: xh-0006
  text: "fill the glass with water"
  tasks:
    - "pouring fill s | container=the glass | theme=water"
- id: xh-0007
  text: "fill a glass of water for me"
  tasks:
    - "pouring fill s | container=a glass | theme=water | beneficiary=for me"
- id: xh-0008
  text: "can u pour me some water"
  tasks:
    - "pouring pour s | beneficiary=me | theme=some water"
- id: xh-0009
  text: "pls pour me a glass of water"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0010
  text: "pour grandma a glass of water"
  tasks:
    - "pouring pour s | beneficiary=grandma | container=a glass | theme=water"
- id: xh-0011
  text: "pour a glass of water for anna"
  tasks:
    - "pouring pour s | container=a glass | theme=water | beneficiary=for anna"
- id: xh-0012
  text: "I'm thirsty, pour me a glass of water"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0013
  text: "pour me a tumbler of water"
  tasks:
    - "pouring pour s | beneficiary=me | container=a tumbler | theme=water"
- id: xh-0014
  text: "go to the kitchen and pour me a glass of water"
  tasks:
    - "motion go s | goal=to the kitchen"
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0015
  text: "pour me a glass of water then switch off the tv"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
    - "switching switch s | state=off | theme=the tv"
- id: xh-0016
  text: "if the kettle is off pour me a glass of water"
  tasks:
    - "check_state is c | theme=the kettle | state=off"
    - "pouring pour dp | beneficiary=me | container=a glass | theme=water"
- id: xh-0017
  text: "pour water in the glass and bring it to tom"
  tasks:
    - "pouring pour s | theme=water | container=the glass"
    - "bringing bring s | theme=it->the glass | beneficiary=to tom"
- id: xh-0018
  text: "um pour me a glass of water real quick"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
- id: xh-0019
  text: "pour the water"
  tasks:
    - "pouring pour s | theme=the water"
- id: xh-0020
  text: "fill up the glass"
  tasks:
    - "pouring fill s | container=the glass"
- id: xh-0021
  text: "follow me"
  tasks:
    - "following follow s | theme=me"
- id: xh-0022
  text: "Follow me."
  tasks:
    - "following Follow s | theme=me"
- id: xh-0023
  text: "follow me please"
  tasks:
    - "following follow s | theme=me"
- id: xh-0024
  text: "hey robot follow me"
  tasks:
    - "following follow s | theme=me"
- id: xh-0025
  text: "can you follow me"
  tasks:
    - "following follow s | theme=me"
- id: xh-0026
  text: "follow grandma"
  tasks:
    - "following follow s | theme=grandma"
- id: xh-0027
  text: "come on follow me"
  tasks:
    - "following follow s | theme=me"
- id: xh-0028
  text: "folow me"
  tasks:
    - "following folow s | theme=me"
- id: xh-0029
  text: "follow anna around"
  tasks:
    - "following follow s | theme=anna"
- id: xh-0030
  text: "turn around and follow me"
  tasks:
    - "motion turn s | direction=around"
    - "following follow s | theme=me"
- id: xh-0031
  text: "switch off the lamp and follow me"
  tasks:
    - "switching switch s | state=off | theme=the lamp"
    - "following follow s | theme=me"
- id: xh-0032
  text: "follow me and then wait here"
  tasks:
    - "following follow s | theme=me"
    - "waiting wait s"
- id: xh-0033
  text: "accompany me"
  tasks:
    - "following accompany s | theme=me"
- id: xh-0034
  text: "stick with me and follow me"
  tasks:
    - "following follow s | theme=me"
- id: xh-0035
  text: "wait here until I come back"
  tasks:
    - "waiting wait s"
- id: xh-0036
  text: "wait here"
  tasks:
    - "waiting wait s"
- id: xh-0037
  text: "Wait here until I'm back."
  tasks:
    - "waiting Wait s"
- id: xh-0038
  text: "please wait here for me"
  tasks:
    - "waiting wait s"
- id: xh-0039
  text: "stay here until i come back"
  tasks:
    - "waiting stay s"
- id: xh-0040
  text: "just wait there"
  tasks:
    - "waiting wait s"
- id: xh-0041
  text: "hang on here until I get back"
  tasks:
    - "waiting hang s"
- id: xh-0042
  text: "wait for me here"
  tasks:
    - "waiting wait s"
- id: xh-0043
  text: "go to the hallway and wait there until I come back"
  tasks:
    - "motion go s | goal=to the hallway"
    - "waiting wait s"
- id: xh-0044
  text: "bring me the remote and then wait here"
  tasks:
    - "bringing bring s | beneficiary=me | theme=the remote"
    - "waiting wait s"
- id: xh-0045
  text: "pour me a glass of water and wait here until I come back"
  tasks:
    - "pouring pour s | beneficiary=me | container=a glass | theme=water"
    - "waiting wait s"
- id: xh-0046
  text: "wait here and then follow me"
  tasks:
    - "waiting wait s"
    - "following follow s | theme=me"
- id: xh-0047
  text: "stay put till i come back"
  tasks:
    - "waiting stay s"
- id: xh-0048
  text: "wait until I return"
  tasks:
    - "waiting wait s"
