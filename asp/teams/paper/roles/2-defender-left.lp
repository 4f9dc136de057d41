% The left defender. Besides defending, it goes for the ball up the field (with
% the striker, two of us contest the ball there), while the right defender
% always stays back.
#const myLane = left.
#include "../defender.lp".

desire(getBall, 22) :- not ballInOurHalf, not weHaveBall, not lost(ball).
#include "../chase.lp".
