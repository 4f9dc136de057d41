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
% The earliest intention rule that applies at the highest importance I.
_top_rule(R, I) :- _top_importance(I), R = #min { R' : _applicable(R', _, I) }.

% - _selected/3 ---------------------------------------------------------------
% Within one rule, instances tie-break to the plan smallest in clingo's term order.
_selected(P, none, R) :- _first_reaction(R), P = #min { Q : _reaction_rule(R, Q) }.
_selected(P, I, R) :- _top_rule(R, I), P = #min { Q : _applicable(R, Q, I) }.
