% =============================================================================
% The sensorial sub-layer's interface (section 3.2 of the paper; specs/executive.md,
% implemented by python/bdi/executive/sensorial.py).
%
% Every cycle the executive layer turns the latest vision packet (and the
% referee's score) into these atoms, for one agent. Names are relative to the
% agent: `me`, its teammates t0..t3 (by shirt number; t0 is the goalkeeper) and
% the opponents o0..o3; the field is seen in the team's own frame, attacking
% toward the opponent penalty area, `left` to the left of that direction.
% Every team agent includes this file; it grounds on its own.
% =============================================================================

% ---- Domains (strict information) --------------------------------------------
% - band/2, zone/1 ------------------------------------------------------------
%* band(N, Zone): the zone bands across the field, N = 0 (our penalty area) to 4
   (theirs); the executive layer reads their order from here. *%
band(0, myPenArea). band(1, myArea). band(2, middle). band(3, opArea). band(4, opPenArea).
zone(Z) :- band(_, Z).

% - laneSide/2, lane/1 --------------------------------------------------------
%* laneSide(Lane, S): the three lanes along the field; S is the side of the
   field's middle line the lane lies on (+1 left, -1 right, in the team's frame). *%
laneSide(left, 1). laneSide(center, 0). laneSide(right, -1).
lane(L) :- laneSide(L, _).

% - robots --------------------------------------------------------------------
% me, our teammates by shirt number (t0 the goalkeeper), the opponents.
teamMate(t0; t1; t2; t3).
opponent(o0; o1; o2; o3).
robot(me).
robot(R) :- teamMate(R).
robot(R) :- opponent(R).
ourRobot(me).
ourRobot(R) :- teamMate(R).
object(R) :- robot(R).
object(ball).

% - domains of the other sensed predicates --------------------------------------
ballDirection(toUs; toThem).
distance(near; mid; far).
target(ball; goal).
target(R) :- teamMate(R).

% ---- Basic information (coordinates, quantised) ------------------------------
%* pos(Zone, Lane, Object): Object is in that zone band and lane. *%
#external pos(Z, L, O) : zone(Z), lane(L), object(O).
%* ballMoving(Dir): the ball rolls toward our goal (toUs) or theirs (toThem). *%
#external ballMoving(D) : ballDirection(D).

% ---- Inferred information (arithmetic over coordinates) ----------------------
%* hasBall(R): robot R has the ball at its front. *%
#external hasBall(R) : robot(R).
%* closest(R): R is the robot closest to the ball, of either team. *%
#external closest(R) : robot(R).
%* closestMate(R): R is the robot of our team (me or a teammate) closest to it. *%
#external closestMate(R) : ourRobot(R).
%* ballDist(R, D): robot R is near (< 0.25 m), mid (< 0.7 m) or far from the ball. *%
#external ballDist(R, D) : robot(R), distance(D).
%* pathBlocked(T): a robot stands on the straight way from me to T. *%
#external pathBlocked(T) : target(T).
%* Our score against theirs. *%
#external losing.
#external winning.
#external tied.

% ---- Sensorial failure ---------------------------------------------------------
%* stale(O): O was not seen lately; its estimate is kept, but is old. *%
#external stale(O) : object(O).
%* lost(O): O has not been seen for too long; nothing else is said about it. *%
#external lost(O) : object(O).

% ---- Admissible perceptions ----------------------------------------------------
%* seen(O): O's position is perceived (a belief the constraints below use). *%
seen(O) :- pos(_, _, O).

% One place per object (counted, so that the ground size is linear in the zones, not
% quadratic); what is said of a robot and the ball needs both seen.
:- object(O), #count { Z, L : pos(Z, L, O) } > 1.
:- hasBall(R), not seen(R).
:- closest(R), not seen(R).
:- closestMate(R), not seen(R).
:- ballDist(R, _), not seen(R).
:- hasBall(_), not seen(ball).
:- closest(_), not seen(ball).
:- ballDist(_, _), not seen(ball).
:- ballMoving(_), not seen(ball).
:- pathBlocked(T), T != goal, not seen(T).
% At most one holder, closest robot, closest teammate, distance per robot, direction.
:- #count { R : hasBall(R) } > 1.
:- #count { R : closest(R) } > 1.
:- #count { R : closestMate(R) } > 1.
:- robot(R), #count { D : ballDist(R, D) } > 1.
:- #count { D : ballMoving(D) } > 1.
:- lost(O), pos(_, _, O).
:- lost(O), stale(O).
% The score is always known: exactly one of losing, winning, tied.
:- losing, winning.
:- losing, tied.
:- winning, tied.
:- not losing, not winning, not tied.
