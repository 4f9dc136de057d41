% =============================================================================
% Steps 2 and 4: applicable reactive rules and applicable intentions (Def. 6).
%
% A reactive rule applies when its guard holds: _reaction_rule(R, P) itself
% (interface.lp). Which of the two kinds is selected from is step 5's concern.
% =============================================================================

% - _applicable/3 -------------------------------------------------------------
% Step 4: intention rule R applies with plan P when its guard holds and the
% desire it achieves is justified; the intention carries that desire's importance.
_applicable(R, P, I) :- _intention_rule(R, K, P), _justified(K, I).
