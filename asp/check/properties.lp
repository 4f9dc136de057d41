% =============================================================================
% The checker's view of an agent (specs/checks.md).
%
% The checker grounds the agent with the engine's encoding, then leaves every
% sensed external free: each stable model is then one admissible percept (the
% constraints hold, since _report_inadmissible stays false) with one running plan
% or none, and its deliberation. Brave reasoning collects every _holds/1 fact
% true in at least one model; a property is violated for all percepts when its
% fact is missing, and a witness is a model that holds the fact.
% =============================================================================

% - the running plan ----------------------------------------------------------
% Any plan the rules can propose may be running, or none; never two.
:- running(P), running(Q), P != Q.

% - _holds(justifiable(I)) ----------------------------------------------------
% The justification of desire rule I holds.
_holds(justifiable(I)) :- _desire_rule(I, _, _).

% - _holds(applicable(R)) -----------------------------------------------------
% Intention or reactive rule R applies (Def. 6, or its guard for a reaction).
_holds(applicable(R)) :- _applicable(R, _, _).
_holds(applicable(R)) :- _reaction_rule(R, _).

% - _holds(unshadowed(R)) -----------------------------------------------------
% Rule R applies at importance I and no earlier intention rule applies with at
% least that importance; for a reactive rule, no earlier reactive rule applies.
_outranked(R, I) :- _applicable(R, _, I), _applicable(Q, _, J), Q < R, J >= I.
_holds(unshadowed(R)) :- _applicable(R, _, I), not _outranked(R, I).
_preempted(R) :- _reaction_rule(R, _), _reaction_rule(Q, _), Q < R.
_holds(unshadowed(R)) :- _reaction_rule(R, _), not _preempted(R).

% - _holds(unserved(D)) -------------------------------------------------------
% Desire D is justified but none of the intention rules for D applies.
_serves(K) :- _intention_rule(_, K, _), _justified(K, _).
_holds(unserved(D)) :- _justified(D, _), not _serves(D).

% - _holds(idle) --------------------------------------------------------------
% Nothing is selected.
_holds(idle) :- not _selected(_, _, _).

#show.
#show _holds/1.
