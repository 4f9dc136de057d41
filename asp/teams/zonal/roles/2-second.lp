% The second player: joins the ball only when it is the nearest of us to it (or
% near it), and otherwise supports from the middle band, in the lane away from
% the ball, ready for a loose ball.
#include "../common.lp".

desire(chase, 20) :- ballInPlay, closestMate(me).
desire(chase, 18) :- ballInPlay, ballDist(me, near).
intention(chase, shoot).
intention(commit, shoot) :- running(shoot).
desire(support, 5) :- seen(ball).
intention(support, goto(middle, Away)) :- pos(_, Lane, ball), oppositeLane(Lane, Away),
                                          Away != center.
intention(support, goto(middle, left)) :- pos(_, center, ball).
desire(wait, 1).
intention(wait, goto(middle, center)).
