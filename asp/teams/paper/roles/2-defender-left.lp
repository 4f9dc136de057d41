% The left defender. Besides defending, it goes for the ball anywhere when it is
% the nearest of us to it, or near it; otherwise it leaves the ball to the
% striker: two of us chasing one ball up the field get in each other's way. The
% right defender always stays back.
#const myLane = left.
#include "../defender.lp".

desire(getBall, 22) :- closestMate(me), not lost(ball).
desire(getBall, 21) :- ballDist(me, near), not lost(ball).
#include "../chase.lp".
