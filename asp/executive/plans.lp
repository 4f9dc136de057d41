% =============================================================================
% The plan library: the schematic plans the executive layer's planner manager
% implements (section 3.2 of the paper), by name and arity. A plan an intention
% or reactive rule proposes must be one of these (`bdi check` warns otherwise).
% =============================================================================

%*
#plan(Name, Arity)
The executive layer runs plans Name/Arity.
*%
plan(goto, 1).       % go to an object: goto(ball), goto(Robot)
plan(goto, 2).       % go to a zone of the field: goto(Zone, Lane)
plan(pass, 1).       % pass the ball to a teammate: pass(Robot)
plan(kick, 0).       % kick the ball straight ahead
plan(dribbleTo, 2).  % carry the ball to a zone: dribbleTo(Zone, Lane)
plan(clear, 0).      % clear the ball out of the defensive zone
plan(shoot, 0).      % shoot at the opponent goal
plan(guard, 0).      % the goalkeeper keeps between the ball and the goal
plan(mark, 1).       % stand between an opponent, or the ball, and our goal: mark(Robot), mark(ball)
