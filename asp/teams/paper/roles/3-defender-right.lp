% The right defender: the last man, it never leaves our half.
#const myLane = right.
#include "../defender.lp".

% The last man clears every ball in our half, not only one in its lane or near it.
desire(clearance, 21) :- ballInOurHalf, not lost(ball).

% In stop and at their free kick, with the ball in our half (ssl-b only, where the
% referee's state is a percept, asp/executive/ssl-b.lp), the last man stands between the
% ball and our goal; the rules keep it 0.8 m off the ball, where a robot covers the whole
% mouth from a kick-in in our third (their kicker shot straight from our touchline, past a
% keeper at its near post). From the stop on, so that it is there before the kick.
desire(wall, 26) :- gameState(stop), ballInOurHalf.
desire(wall, 26) :- gameState(theirFreeKick), ballInOurHalf.
intention(wall, mark(ball)).
