% =============================================================================
% Steps 2 and 4: applicable reactive rules and applicable intentions (Def. 6).
% =============================================================================

% - _reacting/0 ---------------------------------------------------------------
% Step 2: some reactive rule applies, using only beliefs and the running plan;
% the cycle then selects among reactive rules alone.
_reacting :- _reaction_rule(_, _).

% - _applicable/3 -------------------------------------------------------------
% Step 4: intention rule R applies with plan P when its guard holds and the
% desire it achieves is justified; the intention carries that desire's importance.
_applicable(R, P, I) :- _intention_rule(R, K, P), _justified(K, I).

% - _deliberating/0 -----------------------------------------------------------
% No reactive rule applies and some intention does: select among intentions.
_deliberating :- not _reacting, _applicable(_, _, _).
