; tidyplan: the tidy-up domain for a one-handed mobile manipulator (typed STRIPS).
; The robot drives along (path ?from ?to) (all pairs of distinct locations by default).
; Any location (table, shelf, box) can hold any number of items; see tidy-capacity.pddl
; for shelves with a limited number of free slots. Goals are (on ?item ?location),
; e.g. (on coffee shelf_2) as in Abdo et al.'s robot experiment.
; `object` is PDDL's root type, so the things the robot moves are `item`s.
(define (domain tidy)
  (:requirements :strips :typing)
  (:types item location)
  (:predicates
    (robot-at ?l - location)
    (on ?i - item ?l - location)
    (holding ?i - item)
    (hand-empty)
    (path ?from - location ?to - location))

  (:action navigate
    :parameters (?from - location ?to - location)
    :precondition (and (robot-at ?from) (path ?from ?to))
    :effect (and (not (robot-at ?from)) (robot-at ?to)))

  (:action pick
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (on ?i ?l) (hand-empty))
    :effect (and (holding ?i) (not (on ?i ?l)) (not (hand-empty))))

  (:action place
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?i))
    :effect (and (on ?i ?l) (hand-empty) (not (holding ?i)))))
