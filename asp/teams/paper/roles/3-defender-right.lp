% The right defender: the last man, it never leaves our half.
#const myLane = right.
#include "../defender.lp".

% The last man clears every ball in our half, not only one in its lane or near it.
desire(clearance, 21) :- ballInOurHalf, not lost(ball).
