% The right wing (six a side only; wing.lp).
#const myLane = right.
#include "../wing.lp".
