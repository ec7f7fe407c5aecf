(define (problem p) (:domain other)
 (:objects tea - item table - location)
 (:init (robot-at table) (hand-empty) (on tea table))
 (:goal (on tea table)))
