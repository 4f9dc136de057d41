% The left defender. Besides defending, it goes for the ball anywhere: beside the
% striker, two of us contest every ball (measured against the baseline, 20 pairs
% of 60-s halves: goals 29 - 23, Elo +0, where going only when nearest or near
% gave 17 - 30, Elo -70). The right defender always stays back.
#const myLane = left.
#include "../defender.lp".

desire(getBall, 22) :- not lost(ball).
#include "../chase.lp".
