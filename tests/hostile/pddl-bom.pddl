(define (problem p) (:domain tidy)
 (:objects tea - item table - location)
 (:init (robot-at table) (hand-empty) (on tea table))
 (:goal (on tea table)))
