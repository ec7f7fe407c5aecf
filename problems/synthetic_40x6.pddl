; tidyplan name item_1 = "item 1"
; tidyplan name item_10 = "item 10"
; tidyplan name item_11 = "item 11"
; tidyplan name item_12 = "item 12"
; tidyplan name item_13 = "item 13"
; tidyplan name item_14 = "item 14"
; tidyplan name item_15 = "item 15"
; tidyplan name item_16 = "item 16"
; tidyplan name item_17 = "item 17"
; tidyplan name item_18 = "item 18"
; tidyplan name item_19 = "item 19"
; tidyplan name item_2 = "item 2"
; tidyplan name item_20 = "item 20"
; tidyplan name item_21 = "item 21"
; tidyplan name item_22 = "item 22"
; tidyplan name item_23 = "item 23"
; tidyplan name item_24 = "item 24"
; tidyplan name item_25 = "item 25"
; tidyplan name item_26 = "item 26"
; tidyplan name item_27 = "item 27"
; tidyplan name item_28 = "item 28"
; tidyplan name item_29 = "item 29"
; tidyplan name item_3 = "item 3"
; tidyplan name item_30 = "item 30"
; tidyplan name item_31 = "item 31"
; tidyplan name item_32 = "item 32"
; tidyplan name item_33 = "item 33"
; tidyplan name item_34 = "item 34"
; tidyplan name item_35 = "item 35"
; tidyplan name item_36 = "item 36"
; tidyplan name item_37 = "item 37"
; tidyplan name item_38 = "item 38"
; tidyplan name item_39 = "item 39"
; tidyplan name item_4 = "item 4"
; tidyplan name item_40 = "item 40"
; tidyplan name item_5 = "item 5"
; tidyplan name item_6 = "item 6"
; tidyplan name item_7 = "item 7"
; tidyplan name item_8 = "item 8"
; tidyplan name item_9 = "item 9"
(define (problem synthetic_40x6)
 (:domain tidy)
 (:objects
   item_1 item_2 item_3 item_4 item_5 item_6 item_7 item_8 item_9 item_10 item_11 item_12 item_13 item_14 item_15 item_16 item_17 item_18 item_19 item_20 item_21 item_22 item_23 item_24 item_25 item_26 item_27 item_28 item_29 item_30 item_31 item_32 item_33 item_34 item_35 item_36 item_37 item_38 item_39 item_40 - item
   table shelf_1 shelf_2 shelf_3 shelf_4 shelf_5 shelf_6 - location
 )
 (:init
              (robot-at table)
              (hand-empty)
              (on item_1 shelf_3)
              (on item_2 table)
              (on item_3 shelf_1)
              (on item_4 table)
              (on item_5 table)
              (on item_6 shelf_5)
              (on item_7 table)
              (on item_8 shelf_4)
              (on item_9 table)
              (on item_10 shelf_4)
              (on item_11 shelf_5)
              (on item_12 table)
              (on item_13 shelf_3)
              (on item_14 table)
              (on item_15 table)
              (on item_16 table)
              (on item_17 table)
              (on item_18 shelf_5)
              (on item_19 table)
              (on item_20 table)
              (on item_21 table)
              (on item_22 table)
              (on item_23 table)
              (on item_24 shelf_3)
              (on item_25 table)
              (on item_26 shelf_1)
              (on item_27 table)
              (on item_28 shelf_5)
              (on item_29 table)
              (on item_30 table)
              (on item_31 shelf_3)
              (on item_32 shelf_2)
              (on item_33 table)
              (on item_34 shelf_3)
              (on item_35 table)
              (on item_36 table)
              (on item_37 shelf_1)
              (on item_38 shelf_6)
              (on item_39 shelf_4)
              (on item_40 table)
              (path table shelf_1)
              (path table shelf_2)
              (path table shelf_3)
              (path table shelf_4)
              (path table shelf_5)
              (path table shelf_6)
              (path shelf_1 table)
              (path shelf_1 shelf_2)
              (path shelf_1 shelf_3)
              (path shelf_1 shelf_4)
              (path shelf_1 shelf_5)
              (path shelf_1 shelf_6)
              (path shelf_2 table)
              (path shelf_2 shelf_1)
              (path shelf_2 shelf_3)
              (path shelf_2 shelf_4)
              (path shelf_2 shelf_5)
              (path shelf_2 shelf_6)
              (path shelf_3 table)
              (path shelf_3 shelf_1)
              (path shelf_3 shelf_2)
              (path shelf_3 shelf_4)
              (path shelf_3 shelf_5)
              (path shelf_3 shelf_6)
              (path shelf_4 table)
              (path shelf_4 shelf_1)
              (path shelf_4 shelf_2)
              (path shelf_4 shelf_3)
              (path shelf_4 shelf_5)
              (path shelf_4 shelf_6)
              (path shelf_5 table)
              (path shelf_5 shelf_1)
              (path shelf_5 shelf_2)
              (path shelf_5 shelf_3)
              (path shelf_5 shelf_4)
              (path shelf_5 shelf_6)
              (path shelf_6 table)
              (path shelf_6 shelf_1)
              (path shelf_6 shelf_2)
              (path shelf_6 shelf_3)
              (path shelf_6 shelf_4)
              (path shelf_6 shelf_5)
 )
 (:goal (and 
           (on item_1 shelf_6)
           (on item_2 shelf_4)
           (on item_3 shelf_4)
           (on item_4 shelf_2)
           (on item_5 shelf_2)
           (on item_6 shelf_1)
           (on item_7 shelf_1)
           (on item_8 shelf_1)
           (on item_9 shelf_2)
           (on item_10 shelf_5)
           (on item_11 shelf_4)
           (on item_12 shelf_6)
           (on item_13 shelf_4)
           (on item_14 shelf_4)
           (on item_15 shelf_6)
           (on item_16 shelf_5)
           (on item_17 shelf_4)
           (on item_18 shelf_4)
           (on item_19 shelf_4)
           (on item_20 shelf_6)
           (on item_21 shelf_2)
           (on item_22 shelf_5)
           (on item_23 shelf_5)
           (on item_24 shelf_1)
           (on item_25 shelf_3)
           (on item_26 shelf_6)
           (on item_27 shelf_4)
           (on item_28 shelf_1)
           (on item_29 shelf_5)
           (on item_30 shelf_5)
           (on item_31 shelf_6)
           (on item_32 shelf_2)
           (on item_33 shelf_1)
           (on item_34 shelf_6)
           (on item_35 shelf_1)
           (on item_36 shelf_4)
           (on item_37 shelf_1)
           (on item_38 shelf_2)
           (on item_39 shelf_3)
           (on item_40 shelf_3)
        )
 )
)
