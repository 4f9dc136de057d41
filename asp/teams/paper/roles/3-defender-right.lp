% The right defender: the last man, it never leaves our half.
#const myLane = right.
#include "../defender.lp".
