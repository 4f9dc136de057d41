% =============================================================================
% Strict information every team agent shares: the field's zones and lanes, the
% robots by their names relative to the agent, and the domains of the sensed
% predicates of asp/sensorial.lp.
% =============================================================================

% - zone/1, lane/1 ------------------------------------------------------------
% The five zone bands from our penalty area to theirs, and the three lanes.
zone(myPenArea; myArea; middle; opArea; opPenArea).
lane(left; center; right).

% - ahead/2 -------------------------------------------------------------------
% Zone A is the next band toward the opponent goal from zone B.
ahead(myArea, myPenArea). ahead(middle, myArea). ahead(opArea, middle).
ahead(opPenArea, opArea).

% - oppositeLane/2 ------------------------------------------------------------
oppositeLane(left, right). oppositeLane(right, left). oppositeLane(center, center).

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
