% The left midfielder (six a side, ssl-b): holds the middle on the left.
#const myZone = middle.
#const myLane = left.
#include "../common.lp".
