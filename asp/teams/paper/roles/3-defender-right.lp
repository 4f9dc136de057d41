% The right defender: the last man, it never leaves our half.
#const myLane = right.
#include "../defender.lp".

% The last man clears every ball in our half, not only one in its lane or near it.
desire(clearance, 21) :- ballInOurHalf, not lost(ball).

% At their free kick in our half (a kick-in, a corner; ssl-b only, where the referee's
% state is a percept, asp/executive/ssl-b.lp) the last man stands in the kicker's way to
% our goal: mark puts it between the kicker and the goal, and the rules keep it 0.8 m off
% the ball, where a robot covers the whole mouth from a kick-in in our third (their kick-in
% taker shot straight from our touchline, past a keeper at its near post).
desire(wall, 26) :- gameState(theirFreeKick), ballInOurHalf.
intention(wall, mark(X)) :- closest(X), opponent(X).
