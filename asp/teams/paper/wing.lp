% A wing of the paper's team, up the field on the lane `myLane` (a #const its role
% file sets). Only leagues of six a side (ssl-b) field wings: wait on the lane for
% the ball, go for it when nearest of us, and with it shoot from their half or
% pass to the striker.
#include "common.lp".

% ---- Desires -------------------------------------------------------------------
desire(getBall, 24) :- closestMate(me), not weHaveBall, not lost(ball).
desire(attack, 12) :- hasBall(me).
desire(support, 4).

% ---- Intentions ------------------------------------------------------------------
intention(attack, shoot) :- hasBall(me), pos(Z, _, me), attacking(Z), not pathBlocked(goal).
intention(attack, pass(t1)) :- hasBall(me), not pathBlocked(t1), not lost(t1).
intention(attack, dribbleTo(opArea, myLane)) :- hasBall(me).
intention(defend, goto(Zone, Lane)) :- defensiveZone(Zone, Lane).
intention(support, goto(opArea, myLane)).
#include "chase.lp".
#include "clearing.lp".
