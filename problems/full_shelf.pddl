(define (problem full_shelf)
 (:domain tidy-capacity)
 (:objects
   coffee jam honey - item
   table shelf_1 shelf_2 - location
   n0 n1 n2 - count
 )
 (:init
              (robot-at table)
              (hand-empty)
              (on coffee table)
              (on jam shelf_1)
              (on honey shelf_1)
              (path table shelf_1)
              (path table shelf_2)
              (path shelf_1 table)
              (path shelf_1 shelf_2)
              (path shelf_2 table)
              (path shelf_2 shelf_1)
              (succ n0 n1)
              (succ n1 n2)
              (unlimited table)
              (free shelf_1 n0)
              (free shelf_2 n2)
 )
 (:goal (and 
           (on coffee shelf_1)
           (on jam shelf_2)
        )
 )
)
