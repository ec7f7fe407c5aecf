begin_version
3
end_version
begin_metric
0
end_metric
15
begin_variable
var0
-1
7
Atom robot-at(shelf_1)
Atom robot-at(shelf_2)
Atom robot-at(shelf_3)
Atom robot-at(shelf_4)
Atom robot-at(shelf_5)
Atom robot-at(shelf_6)
Atom robot-at(table)
end_variable
begin_variable
var1
-1
8
Atom on(item_1, shelf_1)
Atom on(item_1, shelf_2)
Atom on(item_1, shelf_3)
Atom on(item_1, shelf_4)
Atom on(item_1, shelf_5)
Atom on(item_1, shelf_6)
Atom on(item_1, table)
<none of those>
end_variable
begin_variable
var2
-1
8
Atom on(item_10, shelf_1)
Atom on(item_10, shelf_2)
Atom on(item_10, shelf_3)
Atom on(item_10, shelf_4)
Atom on(item_10, shelf_5)
Atom on(item_10, shelf_6)
Atom on(item_10, table)
<none of those>
end_variable
begin_variable
var3
-1
8
Atom on(item_11, shelf_1)
Atom on(item_11, shelf_2)
Atom on(item_11, shelf_3)
Atom on(item_11, shelf_4)
Atom on(item_11, shelf_5)
Atom on(item_11, shelf_6)
Atom on(item_11, table)
<none of those>
end_variable
begin_variable
var4
-1
8
Atom on(item_12, shelf_1)
Atom on(item_12, shelf_2)
Atom on(item_12, shelf_3)
Atom on(item_12, shelf_4)
Atom on(item_12, shelf_5)
Atom on(item_12, shelf_6)
Atom on(item_12, table)
<none of those>
end_variable
begin_variable
var5
-1
8
Atom on(item_2, shelf_1)
Atom on(item_2, shelf_2)
Atom on(item_2, shelf_3)
Atom on(item_2, shelf_4)
Atom on(item_2, shelf_5)
Atom on(item_2, shelf_6)
Atom on(item_2, table)
<none of those>
end_variable
begin_variable
var6
-1
8
Atom on(item_3, shelf_1)
Atom on(item_3, shelf_2)
Atom on(item_3, shelf_3)
Atom on(item_3, shelf_4)
Atom on(item_3, shelf_5)
Atom on(item_3, shelf_6)
Atom on(item_3, table)
<none of those>
end_variable
begin_variable
var7
-1
8
Atom on(item_4, shelf_1)
Atom on(item_4, shelf_2)
Atom on(item_4, shelf_3)
Atom on(item_4, shelf_4)
Atom on(item_4, shelf_5)
Atom on(item_4, shelf_6)
Atom on(item_4, table)
<none of those>
end_variable
begin_variable
var8
-1
8
Atom on(item_5, shelf_1)
Atom on(item_5, shelf_2)
Atom on(item_5, shelf_3)
Atom on(item_5, shelf_4)
Atom on(item_5, shelf_5)
Atom on(item_5, shelf_6)
Atom on(item_5, table)
<none of those>
end_variable
begin_variable
var9
-1
8
Atom on(item_6, shelf_1)
Atom on(item_6, shelf_2)
Atom on(item_6, shelf_3)
Atom on(item_6, shelf_4)
Atom on(item_6, shelf_5)
Atom on(item_6, shelf_6)
Atom on(item_6, table)
<none of those>
end_variable
begin_variable
var10
-1
8
Atom on(item_7, shelf_1)
Atom on(item_7, shelf_2)
Atom on(item_7, shelf_3)
Atom on(item_7, shelf_4)
Atom on(item_7, shelf_5)
Atom on(item_7, shelf_6)
Atom on(item_7, table)
<none of those>
end_variable
begin_variable
var11
-1
8
Atom on(item_8, shelf_1)
Atom on(item_8, shelf_2)
Atom on(item_8, shelf_3)
Atom on(item_8, shelf_4)
Atom on(item_8, shelf_5)
Atom on(item_8, shelf_6)
Atom on(item_8, table)
<none of those>
end_variable
begin_variable
var12
-1
13
Atom hand-empty()
Atom holding(item_1)
Atom holding(item_10)
Atom holding(item_11)
Atom holding(item_12)
Atom holding(item_2)
Atom holding(item_3)
Atom holding(item_4)
Atom holding(item_5)
Atom holding(item_6)
Atom holding(item_7)
Atom holding(item_8)
Atom holding(item_9)
end_variable
begin_variable
var13
-1
8
Atom on(item_9, shelf_1)
Atom on(item_9, shelf_2)
Atom on(item_9, shelf_3)
Atom on(item_9, shelf_4)
Atom on(item_9, shelf_5)
Atom on(item_9, shelf_6)
Atom on(item_9, table)
<none of those>
end_variable
begin_variable
var14
-1
2
Atom goal0()
NegatedAtom goal0()
end_variable
12
begin_mutex_group
8
12 1
1 0
1 1
1 2
1 3
1 4
1 5
1 6
end_mutex_group
begin_mutex_group
8
12 2
2 0
2 1
2 2
2 3
2 4
2 5
2 6
end_mutex_group
begin_mutex_group
8
12 3
3 0
3 1
3 2
3 3
3 4
3 5
3 6
end_mutex_group
begin_mutex_group
8
12 4
4 0
4 1
4 2
4 3
4 4
4 5
4 6
end_mutex_group
begin_mutex_group
8
12 5
5 0
5 1
5 2
5 3
5 4
5 5
5 6
end_mutex_group
begin_mutex_group
8
12 6
6 0
6 1
6 2
6 3
6 4
6 5
6 6
end_mutex_group
begin_mutex_group
8
12 7
7 0
7 1
7 2
7 3
7 4
7 5
7 6
end_mutex_group
begin_mutex_group
8
12 8
8 0
8 1
8 2
8 3
8 4
8 5
8 6
end_mutex_group
begin_mutex_group
8
12 9
9 0
9 1
9 2
9 3
9 4
9 5
9 6
end_mutex_group
begin_mutex_group
8
12 10
10 0
10 1
10 2
10 3
10 4
10 5
10 6
end_mutex_group
begin_mutex_group
8
12 11
11 0
11 1
11 2
11 3
11 4
11 5
11 6
end_mutex_group
begin_mutex_group
8
12 12
13 0
13 1
13 2
13 3
13 4
13 5
13 6
end_mutex_group
begin_state
6
3
6
4
0
6
5
6
3
3
6
6
0
6
1
end_state
begin_goal
1
14 0
end_goal
211
begin_operator
navigate shelf_1 shelf_2
0
1
0 0 0 1
1
end_operator
begin_operator
navigate shelf_1 shelf_3
0
1
0 0 0 2
1
end_operator
begin_operator
navigate shelf_1 shelf_4
0
1
0 0 0 3
1
end_operator
begin_operator
navigate shelf_1 shelf_5
0
1
0 0 0 4
1
end_operator
begin_operator
navigate shelf_1 shelf_6
0
1
0 0 0 5
1
end_operator
begin_operator
navigate shelf_1 table
0
1
0 0 0 6
1
end_operator
begin_operator
navigate shelf_2 shelf_1
0
1
0 0 1 0
1
end_operator
begin_operator
navigate shelf_2 shelf_3
0
1
0 0 1 2
1
end_operator
begin_operator
navigate shelf_2 shelf_4
0
1
0 0 1 3
1
end_operator
begin_operator
navigate shelf_2 shelf_5
0
1
0 0 1 4
1
end_operator
begin_operator
navigate shelf_2 shelf_6
0
1
0 0 1 5
1
end_operator
begin_operator
navigate shelf_2 table
0
1
0 0 1 6
1
end_operator
begin_operator
navigate shelf_3 shelf_1
0
1
0 0 2 0
1
end_operator
begin_operator
navigate shelf_3 shelf_2
0
1
0 0 2 1
1
end_operator
begin_operator
navigate shelf_3 shelf_4
0
1
0 0 2 3
1
end_operator
begin_operator
navigate shelf_3 shelf_5
0
1
0 0 2 4
1
end_operator
begin_operator
navigate shelf_3 shelf_6
0
1
0 0 2 5
1
end_operator
begin_operator
navigate shelf_3 table
0
1
0 0 2 6
1
end_operator
begin_operator
navigate shelf_4 shelf_1
0
1
0 0 3 0
1
end_operator
begin_operator
navigate shelf_4 shelf_2
0
1
0 0 3 1
1
end_operator
begin_operator
navigate shelf_4 shelf_3
0
1
0 0 3 2
1
end_operator
begin_operator
navigate shelf_4 shelf_5
0
1
0 0 3 4
1
end_operator
begin_operator
navigate shelf_4 shelf_6
0
1
0 0 3 5
1
end_operator
begin_operator
navigate shelf_4 table
0
1
0 0 3 6
1
end_operator
begin_operator
navigate shelf_5 shelf_1
0
1
0 0 4 0
1
end_operator
begin_operator
navigate shelf_5 shelf_2
0
1
0 0 4 1
1
end_operator
begin_operator
navigate shelf_5 shelf_3
0
1
0 0 4 2
1
end_operator
begin_operator
navigate shelf_5 shelf_4
0
1
0 0 4 3
1
end_operator
begin_operator
navigate shelf_5 shelf_6
0
1
0 0 4 5
1
end_operator
begin_operator
navigate shelf_5 table
0
1
0 0 4 6
1
end_operator
begin_operator
navigate shelf_6 shelf_1
0
1
0 0 5 0
1
end_operator
begin_operator
navigate shelf_6 shelf_2
0
1
0 0 5 1
1
end_operator
begin_operator
navigate shelf_6 shelf_3
0
1
0 0 5 2
1
end_operator
begin_operator
navigate shelf_6 shelf_4
0
1
0 0 5 3
1
end_operator
begin_operator
navigate shelf_6 shelf_5
0
1
0 0 5 4
1
end_operator
begin_operator
navigate shelf_6 table
0
1
0 0 5 6
1
end_operator
begin_operator
navigate table shelf_1
0
1
0 0 6 0
1
end_operator
begin_operator
navigate table shelf_2
0
1
0 0 6 1
1
end_operator
begin_operator
navigate table shelf_3
0
1
0 0 6 2
1
end_operator
begin_operator
navigate table shelf_4
0
1
0 0 6 3
1
end_operator
begin_operator
navigate table shelf_5
0
1
0 0 6 4
1
end_operator
begin_operator
navigate table shelf_6
0
1
0 0 6 5
1
end_operator
begin_operator
pick item_1 shelf_1
1
0 0
2
0 12 0 1
0 1 0 7
1
end_operator
begin_operator
pick item_1 shelf_2
1
0 1
2
0 12 0 1
0 1 1 7
1
end_operator
begin_operator
pick item_1 shelf_3
1
0 2
2
0 12 0 1
0 1 2 7
1
end_operator
begin_operator
pick item_1 shelf_4
1
0 3
2
0 12 0 1
0 1 3 7
1
end_operator
begin_operator
pick item_1 shelf_5
1
0 4
2
0 12 0 1
0 1 4 7
1
end_operator
begin_operator
pick item_1 shelf_6
1
0 5
2
0 12 0 1
0 1 5 7
1
end_operator
begin_operator
pick item_1 table
1
0 6
2
0 12 0 1
0 1 6 7
1
end_operator
begin_operator
pick item_10 shelf_1
1
0 0
2
0 12 0 2
0 2 0 7
1
end_operator
begin_operator
pick item_10 shelf_2
1
0 1
2
0 12 0 2
0 2 1 7
1
end_operator
begin_operator
pick item_10 shelf_3
1
0 2
2
0 12 0 2
0 2 2 7
1
end_operator
begin_operator
pick item_10 shelf_4
1
0 3
2
0 12 0 2
0 2 3 7
1
end_operator
begin_operator
pick item_10 shelf_5
1
0 4
2
0 12 0 2
0 2 4 7
1
end_operator
begin_operator
pick item_10 shelf_6
1
0 5
2
0 12 0 2
0 2 5 7
1
end_operator
begin_operator
pick item_10 table
1
0 6
2
0 12 0 2
0 2 6 7
1
end_operator
begin_operator
pick item_11 shelf_1
1
0 0
2
0 12 0 3
0 3 0 7
1
end_operator
begin_operator
pick item_11 shelf_2
1
0 1
2
0 12 0 3
0 3 1 7
1
end_operator
begin_operator
pick item_11 shelf_3
1
0 2
2
0 12 0 3
0 3 2 7
1
end_operator
begin_operator
pick item_11 shelf_4
1
0 3
2
0 12 0 3
0 3 3 7
1
end_operator
begin_operator
pick item_11 shelf_5
1
0 4
2
0 12 0 3
0 3 4 7
1
end_operator
begin_operator
pick item_11 shelf_6
1
0 5
2
0 12 0 3
0 3 5 7
1
end_operator
begin_operator
pick item_11 table
1
0 6
2
0 12 0 3
0 3 6 7
1
end_operator
begin_operator
pick item_12 shelf_1
1
0 0
2
0 12 0 4
0 4 0 7
1
end_operator
begin_operator
pick item_12 shelf_2
1
0 1
2
0 12 0 4
0 4 1 7
1
end_operator
begin_operator
pick item_12 shelf_3
1
0 2
2
0 12 0 4
0 4 2 7
1
end_operator
begin_operator
pick item_12 shelf_4
1
0 3
2
0 12 0 4
0 4 3 7
1
end_operator
begin_operator
pick item_12 shelf_5
1
0 4
2
0 12 0 4
0 4 4 7
1
end_operator
begin_operator
pick item_12 shelf_6
1
0 5
2
0 12 0 4
0 4 5 7
1
end_operator
begin_operator
pick item_12 table
1
0 6
2
0 12 0 4
0 4 6 7
1
end_operator
begin_operator
pick item_2 shelf_1
1
0 0
2
0 12 0 5
0 5 0 7
1
end_operator
begin_operator
pick item_2 shelf_2
1
0 1
2
0 12 0 5
0 5 1 7
1
end_operator
begin_operator
pick item_2 shelf_3
1
0 2
2
0 12 0 5
0 5 2 7
1
end_operator
begin_operator
pick item_2 shelf_4
1
0 3
2
0 12 0 5
0 5 3 7
1
end_operator
begin_operator
pick item_2 shelf_5
1
0 4
2
0 12 0 5
0 5 4 7
1
end_operator
begin_operator
pick item_2 shelf_6
1
0 5
2
0 12 0 5
0 5 5 7
1
end_operator
begin_operator
pick item_2 table
1
0 6
2
0 12 0 5
0 5 6 7
1
end_operator
begin_operator
pick item_3 shelf_1
1
0 0
2
0 12 0 6
0 6 0 7
1
end_operator
begin_operator
pick item_3 shelf_2
1
0 1
2
0 12 0 6
0 6 1 7
1
end_operator
begin_operator
pick item_3 shelf_3
1
0 2
2
0 12 0 6
0 6 2 7
1
end_operator
begin_operator
pick item_3 shelf_4
1
0 3
2
0 12 0 6
0 6 3 7
1
end_operator
begin_operator
pick item_3 shelf_5
1
0 4
2
0 12 0 6
0 6 4 7
1
end_operator
begin_operator
pick item_3 shelf_6
1
0 5
2
0 12 0 6
0 6 5 7
1
end_operator
begin_operator
pick item_3 table
1
0 6
2
0 12 0 6
0 6 6 7
1
end_operator
begin_operator
pick item_4 shelf_1
1
0 0
2
0 12 0 7
0 7 0 7
1
end_operator
begin_operator
pick item_4 shelf_2
1
0 1
2
0 12 0 7
0 7 1 7
1
end_operator
begin_operator
pick item_4 shelf_3
1
0 2
2
0 12 0 7
0 7 2 7
1
end_operator
begin_operator
pick item_4 shelf_4
1
0 3
2
0 12 0 7
0 7 3 7
1
end_operator
begin_operator
pick item_4 shelf_5
1
0 4
2
0 12 0 7
0 7 4 7
1
end_operator
begin_operator
pick item_4 shelf_6
1
0 5
2
0 12 0 7
0 7 5 7
1
end_operator
begin_operator
pick item_4 table
1
0 6
2
0 12 0 7
0 7 6 7
1
end_operator
begin_operator
pick item_5 shelf_1
1
0 0
2
0 12 0 8
0 8 0 7
1
end_operator
begin_operator
pick item_5 shelf_2
1
0 1
2
0 12 0 8
0 8 1 7
1
end_operator
begin_operator
pick item_5 shelf_3
1
0 2
2
0 12 0 8
0 8 2 7
1
end_operator
begin_operator
pick item_5 shelf_4
1
0 3
2
0 12 0 8
0 8 3 7
1
end_operator
begin_operator
pick item_5 shelf_5
1
0 4
2
0 12 0 8
0 8 4 7
1
end_operator
begin_operator
pick item_5 shelf_6
1
0 5
2
0 12 0 8
0 8 5 7
1
end_operator
begin_operator
pick item_5 table
1
0 6
2
0 12 0 8
0 8 6 7
1
end_operator
begin_operator
pick item_6 shelf_1
1
0 0
2
0 12 0 9
0 9 0 7
1
end_operator
begin_operator
pick item_6 shelf_2
1
0 1
2
0 12 0 9
0 9 1 7
1
end_operator
begin_operator
pick item_6 shelf_3
1
0 2
2
0 12 0 9
0 9 2 7
1
end_operator
begin_operator
pick item_6 shelf_4
1
0 3
2
0 12 0 9
0 9 3 7
1
end_operator
begin_operator
pick item_6 shelf_5
1
0 4
2
0 12 0 9
0 9 4 7
1
end_operator
begin_operator
pick item_6 shelf_6
1
0 5
2
0 12 0 9
0 9 5 7
1
end_operator
begin_operator
pick item_6 table
1
0 6
2
0 12 0 9
0 9 6 7
1
end_operator
begin_operator
pick item_7 shelf_1
1
0 0
2
0 12 0 10
0 10 0 7
1
end_operator
begin_operator
pick item_7 shelf_2
1
0 1
2
0 12 0 10
0 10 1 7
1
end_operator
begin_operator
pick item_7 shelf_3
1
0 2
2
0 12 0 10
0 10 2 7
1
end_operator
begin_operator
pick item_7 shelf_4
1
0 3
2
0 12 0 10
0 10 3 7
1
end_operator
begin_operator
pick item_7 shelf_5
1
0 4
2
0 12 0 10
0 10 4 7
1
end_operator
begin_operator
pick item_7 shelf_6
1
0 5
2
0 12 0 10
0 10 5 7
1
end_operator
begin_operator
pick item_7 table
1
0 6
2
0 12 0 10
0 10 6 7
1
end_operator
begin_operator
pick item_8 shelf_1
1
0 0
2
0 12 0 11
0 11 0 7
1
end_operator
begin_operator
pick item_8 shelf_2
1
0 1
2
0 12 0 11
0 11 1 7
1
end_operator
begin_operator
pick item_8 shelf_3
1
0 2
2
0 12 0 11
0 11 2 7
1
end_operator
begin_operator
pick item_8 shelf_4
1
0 3
2
0 12 0 11
0 11 3 7
1
end_operator
begin_operator
pick item_8 shelf_5
1
0 4
2
0 12 0 11
0 11 4 7
1
end_operator
begin_operator
pick item_8 shelf_6
1
0 5
2
0 12 0 11
0 11 5 7
1
end_operator
begin_operator
pick item_8 table
1
0 6
2
0 12 0 11
0 11 6 7
1
end_operator
begin_operator
pick item_9 shelf_1
1
0 0
2
0 12 0 12
0 13 0 7
1
end_operator
begin_operator
pick item_9 shelf_2
1
0 1
2
0 12 0 12
0 13 1 7
1
end_operator
begin_operator
pick item_9 shelf_3
1
0 2
2
0 12 0 12
0 13 2 7
1
end_operator
begin_operator
pick item_9 shelf_4
1
0 3
2
0 12 0 12
0 13 3 7
1
end_operator
begin_operator
pick item_9 shelf_5
1
0 4
2
0 12 0 12
0 13 4 7
1
end_operator
begin_operator
pick item_9 shelf_6
1
0 5
2
0 12 0 12
0 13 5 7
1
end_operator
begin_operator
pick item_9 table
1
0 6
2
0 12 0 12
0 13 6 7
1
end_operator
begin_operator
place item_1 shelf_1
1
0 0
2
0 12 1 0
0 1 -1 0
1
end_operator
begin_operator
place item_1 shelf_2
1
0 1
2
0 12 1 0
0 1 -1 1
1
end_operator
begin_operator
place item_1 shelf_3
1
0 2
2
0 12 1 0
0 1 -1 2
1
end_operator
begin_operator
place item_1 shelf_4
1
0 3
2
0 12 1 0
0 1 -1 3
1
end_operator
begin_operator
place item_1 shelf_5
1
0 4
2
0 12 1 0
0 1 -1 4
1
end_operator
begin_operator
place item_1 shelf_6
1
0 5
2
0 12 1 0
0 1 -1 5
1
end_operator
begin_operator
place item_1 table
1
0 6
2
0 12 1 0
0 1 -1 6
1
end_operator
begin_operator
place item_10 shelf_1
1
0 0
2
0 12 2 0
0 2 -1 0
1
end_operator
begin_operator
place item_10 shelf_2
1
0 1
2
0 12 2 0
0 2 -1 1
1
end_operator
begin_operator
place item_10 shelf_3
1
0 2
2
0 12 2 0
0 2 -1 2
1
end_operator
begin_operator
place item_10 shelf_4
1
0 3
2
0 12 2 0
0 2 -1 3
1
end_operator
begin_operator
place item_10 shelf_5
1
0 4
2
0 12 2 0
0 2 -1 4
1
end_operator
begin_operator
place item_10 shelf_6
1
0 5
2
0 12 2 0
0 2 -1 5
1
end_operator
begin_operator
place item_10 table
1
0 6
2
0 12 2 0
0 2 -1 6
1
end_operator
begin_operator
place item_11 shelf_1
1
0 0
2
0 12 3 0
0 3 -1 0
1
end_operator
begin_operator
place item_11 shelf_2
1
0 1
2
0 12 3 0
0 3 -1 1
1
end_operator
begin_operator
place item_11 shelf_3
1
0 2
2
0 12 3 0
0 3 -1 2
1
end_operator
begin_operator
place item_11 shelf_4
1
0 3
2
0 12 3 0
0 3 -1 3
1
end_operator
begin_operator
place item_11 shelf_5
1
0 4
2
0 12 3 0
0 3 -1 4
1
end_operator
begin_operator
place item_11 shelf_6
1
0 5
2
0 12 3 0
0 3 -1 5
1
end_operator
begin_operator
place item_11 table
1
0 6
2
0 12 3 0
0 3 -1 6
1
end_operator
begin_operator
place item_12 shelf_1
1
0 0
2
0 12 4 0
0 4 -1 0
1
end_operator
begin_operator
place item_12 shelf_2
1
0 1
2
0 12 4 0
0 4 -1 1
1
end_operator
begin_operator
place item_12 shelf_3
1
0 2
2
0 12 4 0
0 4 -1 2
1
end_operator
begin_operator
place item_12 shelf_4
1
0 3
2
0 12 4 0
0 4 -1 3
1
end_operator
begin_operator
place item_12 shelf_5
1
0 4
2
0 12 4 0
0 4 -1 4
1
end_operator
begin_operator
place item_12 shelf_6
1
0 5
2
0 12 4 0
0 4 -1 5
1
end_operator
begin_operator
place item_12 table
1
0 6
2
0 12 4 0
0 4 -1 6
1
end_operator
begin_operator
place item_2 shelf_1
1
0 0
2
0 12 5 0
0 5 -1 0
1
end_operator
begin_operator
place item_2 shelf_2
1
0 1
2
0 12 5 0
0 5 -1 1
1
end_operator
begin_operator
place item_2 shelf_3
1
0 2
2
0 12 5 0
0 5 -1 2
1
end_operator
begin_operator
place item_2 shelf_4
1
0 3
2
0 12 5 0
0 5 -1 3
1
end_operator
begin_operator
place item_2 shelf_5
1
0 4
2
0 12 5 0
0 5 -1 4
1
end_operator
begin_operator
place item_2 shelf_6
1
0 5
2
0 12 5 0
0 5 -1 5
1
end_operator
begin_operator
place item_2 table
1
0 6
2
0 12 5 0
0 5 -1 6
1
end_operator
begin_operator
place item_3 shelf_1
1
0 0
2
0 12 6 0
0 6 -1 0
1
end_operator
begin_operator
place item_3 shelf_2
1
0 1
2
0 12 6 0
0 6 -1 1
1
end_operator
begin_operator
place item_3 shelf_3
1
0 2
2
0 12 6 0
0 6 -1 2
1
end_operator
begin_operator
place item_3 shelf_4
1
0 3
2
0 12 6 0
0 6 -1 3
1
end_operator
begin_operator
place item_3 shelf_5
1
0 4
2
0 12 6 0
0 6 -1 4
1
end_operator
begin_operator
place item_3 shelf_6
1
0 5
2
0 12 6 0
0 6 -1 5
1
end_operator
begin_operator
place item_3 table
1
0 6
2
0 12 6 0
0 6 -1 6
1
end_operator
begin_operator
place item_4 shelf_1
1
0 0
2
0 12 7 0
0 7 -1 0
1
end_operator
begin_operator
place item_4 shelf_2
1
0 1
2
0 12 7 0
0 7 -1 1
1
end_operator
begin_operator
place item_4 shelf_3
1
0 2
2
0 12 7 0
0 7 -1 2
1
end_operator
begin_operator
place item_4 shelf_4
1
0 3
2
0 12 7 0
0 7 -1 3
1
end_operator
begin_operator
place item_4 shelf_5
1
0 4
2
0 12 7 0
0 7 -1 4
1
end_operator
begin_operator
place item_4 shelf_6
1
0 5
2
0 12 7 0
0 7 -1 5
1
end_operator
begin_operator
place item_4 table
1
0 6
2
0 12 7 0
0 7 -1 6
1
end_operator
begin_operator
place item_5 shelf_1
1
0 0
2
0 12 8 0
0 8 -1 0
1
end_operator
begin_operator
place item_5 shelf_2
1
0 1
2
0 12 8 0
0 8 -1 1
1
end_operator
begin_operator
place item_5 shelf_3
1
0 2
2
0 12 8 0
0 8 -1 2
1
end_operator
begin_operator
place item_5 shelf_4
1
0 3
2
0 12 8 0
0 8 -1 3
1
end_operator
begin_operator
place item_5 shelf_5
1
0 4
2
0 12 8 0
0 8 -1 4
1
end_operator
begin_operator
place item_5 shelf_6
1
0 5
2
0 12 8 0
0 8 -1 5
1
end_operator
begin_operator
place item_5 table
1
0 6
2
0 12 8 0
0 8 -1 6
1
end_operator
begin_operator
place item_6 shelf_1
1
0 0
2
0 12 9 0
0 9 -1 0
1
end_operator
begin_operator
place item_6 shelf_2
1
0 1
2
0 12 9 0
0 9 -1 1
1
end_operator
begin_operator
place item_6 shelf_3
1
0 2
2
0 12 9 0
0 9 -1 2
1
end_operator
begin_operator
place item_6 shelf_4
1
0 3
2
0 12 9 0
0 9 -1 3
1
end_operator
begin_operator
place item_6 shelf_5
1
0 4
2
0 12 9 0
0 9 -1 4
1
end_operator
begin_operator
place item_6 shelf_6
1
0 5
2
0 12 9 0
0 9 -1 5
1
end_operator
begin_operator
place item_6 table
1
0 6
2
0 12 9 0
0 9 -1 6
1
end_operator
begin_operator
place item_7 shelf_1
1
0 0
2
0 12 10 0
0 10 -1 0
1
end_operator
begin_operator
place item_7 shelf_2
1
0 1
2
0 12 10 0
0 10 -1 1
1
end_operator
begin_operator
place item_7 shelf_3
1
0 2
2
0 12 10 0
0 10 -1 2
1
end_operator
begin_operator
place item_7 shelf_4
1
0 3
2
0 12 10 0
0 10 -1 3
1
end_operator
begin_operator
place item_7 shelf_5
1
0 4
2
0 12 10 0
0 10 -1 4
1
end_operator
begin_operator
place item_7 shelf_6
1
0 5
2
0 12 10 0
0 10 -1 5
1
end_operator
begin_operator
place item_7 table
1
0 6
2
0 12 10 0
0 10 -1 6
1
end_operator
begin_operator
place item_8 shelf_1
1
0 0
2
0 12 11 0
0 11 -1 0
1
end_operator
begin_operator
place item_8 shelf_2
1
0 1
2
0 12 11 0
0 11 -1 1
1
end_operator
begin_operator
place item_8 shelf_3
1
0 2
2
0 12 11 0
0 11 -1 2
1
end_operator
begin_operator
place item_8 shelf_4
1
0 3
2
0 12 11 0
0 11 -1 3
1
end_operator
begin_operator
place item_8 shelf_5
1
0 4
2
0 12 11 0
0 11 -1 4
1
end_operator
begin_operator
place item_8 shelf_6
1
0 5
2
0 12 11 0
0 11 -1 5
1
end_operator
begin_operator
place item_8 table
1
0 6
2
0 12 11 0
0 11 -1 6
1
end_operator
begin_operator
place item_9 shelf_1
1
0 0
2
0 12 12 0
0 13 -1 0
1
end_operator
begin_operator
place item_9 shelf_2
1
0 1
2
0 12 12 0
0 13 -1 1
1
end_operator
begin_operator
place item_9 shelf_3
1
0 2
2
0 12 12 0
0 13 -1 2
1
end_operator
begin_operator
place item_9 shelf_4
1
0 3
2
0 12 12 0
0 13 -1 3
1
end_operator
begin_operator
place item_9 shelf_5
1
0 4
2
0 12 12 0
0 13 -1 4
1
end_operator
begin_operator
place item_9 shelf_6
1
0 5
2
0 12 12 0
0 13 -1 5
1
end_operator
begin_operator
place item_9 table
1
0 6
2
0 12 12 0
0 13 -1 6
1
end_operator
begin_operator
reach_goal0 
12
1 5
2 4
3 3
4 5
5 3
6 3
7 1
8 1
9 0
10 0
11 0
13 1
1
0 14 -1 0
1
end_operator
0
