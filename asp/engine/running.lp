% =============================================================================
% Step 1 of the cycle: the percept and the running plan.
%
% The percept is the set of sensed atoms that are true; their domains are the
% agent's own `#external` declarations. The running plan is one more external.
% =============================================================================

% - _plan/1 -------------------------------------------------------------------
% Every plan instance some intention or reactive rule can propose: the domain of
% the running plan, known once the program is grounded.
_plan(P) :- _intention_rule(_, _, P).
_plan(P) :- _reaction_rule(_, P).

%*
#running(P)
The plan the executive layer is running; at most one is true, none when no plan
runs. Read by running-plan preconditions `running(C)` in guards.
*%
#external running(P) : _plan(P).
