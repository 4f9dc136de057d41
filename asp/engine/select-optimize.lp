% =============================================================================
% Step 5, selection by optimisation: choose one applicable candidate and let
% clingo's optimisation find the best one, by importance (priority 3), then rule
% order (priority 2), then plan order within one rule (priority 1). Its rules
% ground only under _policy(optimize).
% =============================================================================

% - _reacting/0 ---------------------------------------------------------------
% Step 2: some reactive rule applies; the cycle then selects among reactive
% rules alone.
_reacting :- _policy(optimize), _reaction_rule(_, _).

% - _deliberating/0 -----------------------------------------------------------
% No reactive rule applies and some intention does: select among intentions.
_deliberating :- _policy(optimize), not _reacting, _applicable(_, _, _).

% - _choose_reaction/2 --------------------------------------------------------
% When a reactive rule applies, exactly one applicable reactive rule is chosen.
1 { _choose_reaction(R, P) : _reaction_rule(R, P) } 1 :- _policy(optimize), _reacting.

% - _choose/3 -----------------------------------------------------------------
% Otherwise, when an intention applies, exactly one applicable intention is chosen.
1 { _choose(R, P, I) : _applicable(R, P, I) } 1 :- _policy(optimize), _deliberating.

% - _plan_rank/3 --------------------------------------------------------------
% N is the position of plan P among the plans of rule R applicable at importance
% I (or `none` for a reactive rule), in clingo's term order: 0 for the smallest.
_plan_rank(R, P, I, N) :- _policy(optimize), _applicable(R, P, I),
                          N = #count { Q : _applicable(R, Q, I), Q < P }.
_plan_rank(R, P, none, N) :- _policy(optimize), _reaction_rule(R, P),
                             N = #count { Q : _reaction_rule(R, Q), Q < P }.

#maximize { I@3,R,P : _choose(R, P, I) }.
#minimize { R@2,P : _choose(R, P, _) ; R@2,P : _choose_reaction(R, P) }.
#minimize { N@1,R,P : _choose(R, P, I), _plan_rank(R, P, I, N) ;
            N@1,R,P : _choose_reaction(R, P), _plan_rank(R, P, none, N) }.

% - _selected/3 ---------------------------------------------------------------
_selected(P, I, R) :- _choose(R, P, I).
_selected(P, none, R) :- _choose_reaction(R, P).
