% The paper team's striker: the intention rules of Example 6, and the desires to
% score, to win the ball when it is the teammate nearest to it, and otherwise to
% wait in support at the centre.
#include "../common.lp".

% ---- Desires -------------------------------------------------------------------
% With the ball in their half and a clear way to goal: score.
desire(score, 30) :- hasBall(me), pos(Z, _, me), attacking(Z), not pathBlocked(goal).
% Contest every ball that none of us has, in our half too: a striker that waited
% up the field for the defenders' clearances left two of us against three there
% (the README's "Tournaments" has the measurements).
desire(getBall, 25) :- not weHaveBall, not lost(ball).
% Attack with the ball whatever the score (the paper only attacks when losing).
desire(attack, 12) :- hasBall(me).
desire(attack, 10) :- hasBall(X), teamMate(X).
desire(support, 2).
% With the ball short of their half's attacking bands and a wing waiting up the
% field with a clear way to it: feed the wing (six a side only: t4 and t5 are
% the wings, ssl-b.lp; a shot from this far is the keeper's; `bdi check` over the
% paper league's percepts warns that it is never justified, as it is not there).
desire(feed, 26) :- hasBall(me), not pos(opArea, _, me), not pos(opPenArea, _, me),
                    freeWing(_).

% ---- Intentions (Example 6, then the team's) -----------------------------------
intention(attack, shoot) :- hasBall(me), pos(opPenArea, _, me).
intention(attack, pass(X)) :- hasBall(me), pathBlocked(goal), teamMate(X),
                              pos(Z, _, X), attacking(Z), not pathBlocked(X).
intention(attack, dribbleTo(opPenArea, Lane)) :- hasBall(me), pos(_, Lane, me).
intention(attack, goto(Zone, Lane)) :- offensiveZone(Zone, Lane).
intention(defend, goto(Zone, Lane)) :- defensiveZone(Zone, Lane).
intention(score, shoot).
intention(feed, pass(X)) :- freeWing(X).
#include "../chase.lp".
intention(support, goto(opArea, center)).
intention(commit, dribbleTo(Zone, Lane)) :- running(dribbleTo(Zone, Lane)).
#include "../clearing.lp".
