% =============================================================================
% The paper's team: the agent of the paper's Examples 2, 4 and 6 (see
% asp/examples/paper.lp), grown into a team. Every role includes this file:
% the beliefs the team shares, the paper's desires with their importances, and
% the paper's reactive rule. Roles add their own desires, and the intention
% rules that serve them (chase.lp and clearing.lp are shared by some).
% =============================================================================
#include "../../executive/sensorial.lp".
#include "../common/field.lp".

% ---- Beliefs -----------------------------------------------------------------
% - defensive/1, attacking/1 --------------------------------------------------
% The bands of our half, and of theirs.
defensive(myPenArea; myArea).
attacking(opArea; opPenArea).

% - weHaveBall/0, theyHaveBall/0 ----------------------------------------------
weHaveBall :- hasBall(me).
weHaveBall :- hasBall(X), teamMate(X).
theyHaveBall :- hasBall(X), opponent(X).

% - wing/1 --------------------------------------------------------------------
% The teammates who play up the field on a lane: shirts 4 and 5, fielded only in
% leagues of six a side (ssl-b.lp declares them; in the paper league no rule
% that names a wing ever applies).
wing(t4; t5).

% - freeWing/1 ----------------------------------------------------------------
% A wing waiting in their area, seen, with a clear way to it from me: where the
% ball goes from short of their attacking bands (chase.lp, the striker).
freeWing(X) :- wing(X), pos(opArea, _, X), not pathBlocked(X), not lost(X).

% - ballInOurHalf/0 -----------------------------------------------------------
ballInOurHalf :- pos(Z, _, ball), defensive(Z).

% - offensiveZone/2 (the paper's, Example 2) ----------------------------------
% Attack toward the opponent penalty area, in the lane of the teammate who has
% the ball.
offensiveZone(opPenArea, Lane) :- teamMate(X), hasBall(X), pos(_, Lane, X).

% - defensiveZone/2 (the paper's, Example 2) ----------------------------------
% Defend the zone of the teammate who has the ball, covering the opposite lane;
% when the opponents have it, our area in the ball's lane (never our penalty
% area: the goalkeeper's room).
defensiveZone(Zone, OLane) :- teamMate(X), hasBall(X), pos(Zone, Lane, X),
                              oppositeLane(Lane, OLane).
defensiveZone(myArea, Lane) :- theyHaveBall, pos(_, Lane, ball).

% ---- Commitment ----------------------------------------------------------------
% A ball plan, once running, goes on while the ball is in play, unless something
% more important comes up: the running-plan preconditions keep the robot from
% dithering when its percepts flicker (who is nearest, at which distance).
% (`bdi check` warns that commit is justified where none of its intentions
% applies: so it is, whenever no ball plan runs; that is its meaning.)
desire(commit, 24) :- seen(ball).

% ---- Desires (Example 4; the attack desires are the striker's) -------------------
desire(defend, 5)  :- hasBall(X), teamMate(X).
desire(defend, 20) :- hasBall(X), opponent(X).

% ---- Reactive rule (Example 6) -------------------------------------------------
% With the ball at its front in our penalty area, a robot clears it at once.
reaction(clear) :- pos(myPenArea, _, me), hasBall(me).
