% =============================================================================
% Step 5, selection by aggregates: the one stable model names the selected plan,
% without search. The default policy (chosen by measurement, specs/semantics.md);
% its rules ground only under _policy(aggregate).
% =============================================================================

% - _first_reaction/1 ---------------------------------------------------------
% The first applicable reactive rule in rule order.
_first_reaction(R) :- _policy(aggregate), _reacting, R = #min { R' : _reaction_rule(R', _) }.

% - _top_importance/1 ---------------------------------------------------------
% The highest importance among applicable intentions.
_top_importance(I) :- _policy(aggregate), _deliberating, I = #max { J : _applicable(_, _, J) }.

% - _top_rule/2 ---------------------------------------------------------------
% The earliest intention rule that applies at the highest importance I. Every
% rule applicable at I marks the indexes after its own, up to _last_rule, as
% outranked; the one it leaves unmarked is the earliest. (As `R = #min {...}`
% this grounded one rule per pair of applicable instances: 190,000 of the
% 297,000 ground rules of a 1,500-rule agent; the chain is linear.)
_at_top(R, I) :- _top_importance(I), _applicable(R, _, I).
_outranked(R + 1) :- _at_top(R, _), _last_rule(N), R < N.
_outranked(R + 1) :- _outranked(R), _last_rule(N), R < N.
_top_rule(R, I) :- _at_top(R, I), not _outranked(R).

% - _selected/3 ---------------------------------------------------------------
% Within one rule, instances tie-break to the plan smallest in clingo's term order.
% (The intention's minimum as a bound, not an assignment `P = #min {...}`: one
% ground rule per instance where the assignment grounds one per pair.)
_selected(P, none, R) :- _first_reaction(R), P = #min { Q : _reaction_rule(R, Q) }.
_selected(P, I, R) :- _top_rule(R, I), _applicable(R, P, I),
                      #min { Q : _applicable(R, Q, I) } >= P.
