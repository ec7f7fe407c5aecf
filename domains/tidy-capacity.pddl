; tidyplan: the tidy-up domain with shelf capacity (typed STRIPS, no numeric fluents).
; A location is either `unlimited` (a table) or has a number of free slots, counted with
; `count` objects n0, n1, ... linked by (succ ?n ?n+1). Placing on a counted location takes
; a slot, picking from it frees one, so a full shelf is never over-filled: the planner must
; first clear it, or the problem is unsolvable. Goals are (on ?item ?location).
(define (domain tidy-capacity)
  (:requirements :strips :typing)
  (:types item location count)
  (:predicates
    (robot-at ?l - location)
    (on ?i - item ?l - location)
    (holding ?i - item)
    (hand-empty)
    (path ?from - location ?to - location)
    (unlimited ?l - location)
    (free ?l - location ?n - count)
    (succ ?n - count ?m - count))

  (:action navigate
    :parameters (?from - location ?to - location)
    :precondition (and (robot-at ?from) (path ?from ?to))
    :effect (and (not (robot-at ?from)) (robot-at ?to)))

  (:action pick
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (on ?i ?l) (hand-empty) (unlimited ?l))
    :effect (and (holding ?i) (not (on ?i ?l)) (not (hand-empty))))

  (:action place
    :parameters (?i - item ?l - location)
    :precondition (and (robot-at ?l) (holding ?i) (unlimited ?l))
    :effect (and (on ?i ?l) (hand-empty) (not (holding ?i))))

  (:action pick-counted
    :parameters (?i - item ?l - location ?n - count ?m - count)
    :precondition (and (robot-at ?l) (on ?i ?l) (hand-empty) (free ?l ?n) (succ ?n ?m))
    :effect (and (holding ?i) (not (on ?i ?l)) (not (hand-empty))
                 (not (free ?l ?n)) (free ?l ?m)))

  (:action place-counted
    :parameters (?i - item ?l - location ?n - count ?m - count)
    :precondition (and (robot-at ?l) (holding ?i) (free ?l ?m) (succ ?n ?m))
    :effect (and (on ?i ?l) (hand-empty) (not (holding ?i))
                 (not (free ?l ?m)) (free ?l ?n))))
