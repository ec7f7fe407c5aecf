(define (problem p) (:domain tidy)
 (:objects téa - item table - location)
 (:init (robot-at table) (hand-empty) (on téa table))
 (:goal (on téa table)))
