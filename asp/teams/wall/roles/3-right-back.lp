% The right back: holds our area on the right.
#const myZone = myArea.
#const myLane = right.
#include "../common.lp".
