% A defender of the paper's team, guarding the lane `myLane` (a #const its role
% file sets): clear the ball out of our half when nearest to it, near it, or
% when it comes down its lane; mark an opponent that comes into its part of our
% area; otherwise cover its lane.
#include "common.lp".

% ---- Desires -------------------------------------------------------------------
desire(clearance, 25) :- closestMate(me), ballInOurHalf.
desire(clearance, 24) :- ballDist(me, near), ballInOurHalf.
desire(clearance, 23) :- ballInOurHalf, pos(_, myLane, ball).
desire(mark(X), 15) :- opponent(X), pos(myArea, myLane, X), not hasBall(X).
desire(cover, 3).

% ---- Intentions ------------------------------------------------------------------
intention(defend, mark(X)) :- hasBall(X), opponent(X), pos(Z, _, X), defensive(Z).
intention(defend, goto(Zone, Lane)) :- defensiveZone(Zone, Lane).
intention(clearance, pass(t1)) :- pos(Z, _, t1), attacking(Z), not pathBlocked(t1),
                                  hasBall(me).
intention(clearance, clear).
intention(mark(X), mark(X)).
intention(cover, goto(myArea, myLane)).
#include "clearing.lp".
