% The left wing (six a side only; wing.lp).
#const myLane = left.
#include "../wing.lp".
