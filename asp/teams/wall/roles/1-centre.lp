% The centre: holds the middle of the field.
#const myZone = middle.
#const myLane = center.
#include "../common.lp".
