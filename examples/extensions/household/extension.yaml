# The household extension pack: pouring a drink, following a person, waiting.
# Format: docs/extensions.md. Train with it:
#   decomplex-bt train --extra examples/extensions/household --output my_models
# then every command given --models my_models has its task types and skills.
name: household
summary: pour a drink into a glass, follow a person, wait where the robot is
module: household.py          # the world's simulation functions of the skills below
examples: examples.yaml       # example sentences, in the corpus' hand-file markup

task_types:
  pouring:
    summary: pour a drink into a container; poured for someone, hand it over
    verbs: [pour, fill]
    roles: {container: object, theme: word, beneficiary: person}
    required: [container]
    defaults: {theme: water}
    goal: ["(filled {container})", "(has {beneficiary} {container})"]
    states: {filled: full}     # the world reports a filled container as "full"
    phrase: "pour {theme} into {container}[ for {beneficiary}]"
  following:
    summary: go with a person for a while
    verbs: [follow, accompany]
    roles: {theme: person}
    defaults: {theme: user}
    goal: ["(followed {theme})"]
    phrase: "follow {theme}"
  waiting:
    summary: wait where the robot is, for a bounded time
    verbs: [wait, stay, hang]
    roles: {}
    goal: ["(waited)"]
    phrase: "wait here"

predicates:
  - "(filled ?c - item)"
  - "(followed ?h - person)"
  - "(waited)"

skills:
  - name: pour
    summary: pour water into an empty container standing where the robot is
    params: [{name: container, type: item}]
    label: "Pour water into {container}"
    operator: |
      (:action pour
        :parameters (?c - item ?p - place)
        :precondition (and (robot-at ?p) (obj-at ?c ?p) (handempty))
        :effect (filled ?c))
    pddl_args: [0]
    simulation: pour
  - name: follow
    summary: stay beside a person as they walk, for at most FOLLOW_S simulated seconds
    params: [{name: person, type: person}]
    label: "Follow {person}"
    operator: |
      (:action follow
        :parameters (?h - person ?p - place)
        :precondition (and (robot-at ?p) (person-at ?h ?p))
        :effect (followed ?h))
    pddl_args: [0]
    simulation: follow
  - name: wait
    summary: wait where the robot is until the person is back, for at most WAIT_S simulated seconds
    params: []
    label: "Wait here"
    operator: |
      (:action wait
        :parameters (?p - place)
        :precondition (robot-at ?p)
        :effect (waited))
    pddl_args: []
    simulation: wait
