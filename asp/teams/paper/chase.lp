% =============================================================================
% Chasing the ball up the field, for the roles that do (the striker and the left
% defender, each with its own getBall desire): shoot it toward their goal, and go
% on with the shot once it runs (the desire commit, common.lp).
% =============================================================================
intention(getBall, shoot).
intention(commit, shoot) :- running(shoot).
