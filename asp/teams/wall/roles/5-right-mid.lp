% The right midfielder (six a side, ssl-b): holds the middle on the right.
#const myZone = middle.
#const myLane = right.
#include "../common.lp".
