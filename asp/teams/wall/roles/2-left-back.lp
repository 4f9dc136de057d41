% The left back: holds our area on the left.
#const myZone = myArea.
#const myLane = left.
#include "../common.lp".
