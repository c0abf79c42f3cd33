; The home robot's skills as typed STRIPS for pyperplan (no negative
; preconditions, no equality): "not open" is the positive fact (closed ?c),
; an empty gripper is (handempty). Operator names are the robot's skill names
; (the table in decomplex_bt/contract/skills.py, checked against this file by a
; test); parameters that are not the skill's own arguments (?from of navigate,
; the ?p of switch_on/switch_off/hand_over) only tie the robot's place in and
; are dropped when an operator becomes a skill call (the row's pddl_args).
; Three skills are no operators: check (built from a check_state task or a
; goal), and drive and turn (a relative motion: "back up a little" is the
; drive itself, there is nothing to search for; planning/goals.py builds them
; from the words, and their effect on the planner's state is the table's).
(define (domain home-robot)
  (:requirements :strips :typing)
  (:types
    place item person - object
    room furniture - place)

  (:predicates
    (robot-at ?p - place)
    (handempty)
    (holding ?o - item)
    (obj-at ?o - item ?p - place)      ; on a surface or in a container
    (portable ?o - item)
    (has ?h - person ?o - item)
    (person-at ?h - person ?p - place)
    (surface ?p - place)
    (container ?p - place)
    (accessible ?p - place)            ; a surface, a room, or an open container
    (is-open ?p - place)
    (closed ?p - place)
    (powered ?o - item)
    (unpowered ?o - item)
    (reach ?p - place ?o - item)       ; from ?p the robot can operate appliance ?o
    (searched ?o - item ?p - place))

  (:action navigate
    :parameters (?from - place ?to - place)
    :precondition (robot-at ?from)
    :effect (and (robot-at ?to) (not (robot-at ?from))))

  (:action pick
    :parameters (?o - item ?p - place)
    :precondition (and (robot-at ?p) (obj-at ?o ?p) (portable ?o) (handempty) (accessible ?p))
    :effect (and (holding ?o) (not (handempty)) (not (obj-at ?o ?p))))

  (:action place_on
    :parameters (?o - item ?s - place)
    :precondition (and (robot-at ?s) (holding ?o) (surface ?s))
    :effect (and (obj-at ?o ?s) (handempty) (not (holding ?o))))

  (:action place_in
    :parameters (?o - item ?c - place)
    :precondition (and (robot-at ?c) (holding ?o) (container ?c) (accessible ?c))
    :effect (and (obj-at ?o ?c) (handempty) (not (holding ?o))))

  (:action open
    :parameters (?c - place)
    :precondition (and (robot-at ?c) (closed ?c))
    :effect (and (is-open ?c) (accessible ?c) (not (closed ?c))))

  (:action close
    :parameters (?c - place)
    :precondition (and (robot-at ?c) (is-open ?c))
    :effect (and (closed ?c) (not (is-open ?c)) (not (accessible ?c))))

  (:action switch_on
    :parameters (?a - item ?p - place)
    :precondition (and (robot-at ?p) (reach ?p ?a) (unpowered ?a))
    :effect (and (powered ?a) (not (unpowered ?a))))

  (:action switch_off
    :parameters (?a - item ?p - place)
    :precondition (and (robot-at ?p) (reach ?p ?a) (powered ?a))
    :effect (and (unpowered ?a) (not (powered ?a))))

  (:action hand_over
    :parameters (?o - item ?h - person ?p - place)
    :precondition (and (robot-at ?p) (person-at ?h ?p) (holding ?o))
    :effect (and (has ?h ?o) (handempty) (not (holding ?o))))

  (:action search
    :parameters (?o - item ?p - place)
    :precondition (and (robot-at ?p) (accessible ?p))
    :effect (searched ?o ?p)))
