% =============================================================================
% Field players (the striker and the defenders) go on with a clearance while the
% ball is still in our half (the desire commit, common.lp); the goalkeeper goes
% back to guarding instead.
% =============================================================================
intention(commit, clear) :- running(clear), ballInOurHalf.
