% =============================================================================
% Step 3: justified desires (Def. 4).
% =============================================================================

% - _desire/1 -----------------------------------------------------------------
% D is justified by at least one desire rule.
_desire(D) :- _desire_rule(_, D, _).

% - _justified/2 --------------------------------------------------------------
% [D, Imp]: a desire justified by several rules keeps the highest importance.
% (The maximum of an empty set, #inf, cannot occur once _desire(D) holds; the
% comparison keeps the grounder from considering it.)
_justified(D, I) :- _desire(D), I = #max { J : _desire_rule(_, D, J) }, I != #inf.
