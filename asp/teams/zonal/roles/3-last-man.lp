% The last man: clears every ball that comes into our half, and otherwise waits
% in our area, in the ball's lane, between the ball and our goal.
#include "../common.lp".

desire(clearance, 22) :- ballInOurHalf, ballInPlay.
intention(clearance, clear).
intention(commit, clear) :- running(clear), ballInOurHalf.
desire(hold, 3) :- pos(_, _, ball).
intention(hold, goto(myArea, Lane)) :- pos(_, Lane, ball).
desire(wait, 1).
intention(wait, goto(myArea, center)).
