% =============================================================================
% The zonal team: a reference opponent. Roles go by who is nearest the ball,
% not by fixed places: one forward always contests the ball, a second player
% joins in only when it is the nearest of us, a last man clears the ball out
% of our half and otherwise waits in front of our penalty area, and the
% goalkeeper is the paper team's (guard, and the reactive clearance).
% Every role includes this file.
% =============================================================================
#include "../../executive/sensorial.lp".
#include "../common/field.lp".

% ---- Beliefs -----------------------------------------------------------------
% - ourHalf/1: the bands of our half.
ourHalf(myPenArea; myArea).
% - ballInOurHalf/0
ballInOurHalf :- pos(Z, _, ball), ourHalf(Z).
% - ballInPlay/0: the ball is seen, and not only remembered.
ballInPlay :- seen(ball), not lost(ball).

% ---- Commitment ----------------------------------------------------------------
% A ball plan, once running, goes on while the ball is in play (unless something
% more important comes up), so that flickering percepts do not make a robot
% dither between plans; each role says which of its plans go on. (`bdi check`
% warns that commit is justified where none of its intentions applies: so it is
% whenever no ball plan runs; that is its meaning.)
desire(commit, 24) :- ballInPlay.

% ---- Reactive rule ---------------------------------------------------------------
% With the ball at its front in our penalty area, a robot clears it at once.
reaction(clear) :- pos(myPenArea, _, me), hasBall(me).
