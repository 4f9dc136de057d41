% =============================================================================
% Chasing the ball up the field, for the roles that do (the striker and the left
% defender, each with its own getBall desire): shoot it toward their goal, and go
% on with the shot once it runs (the desire commit, common.lp).
% =============================================================================
% Short of their half's attacking bands, with a wing waiting in their area and a
% clear way to it, the ball goes to the wing instead (six a side only: a shot from
% this far is the keeper's); the pass goes on once it runs. (`bdi check` of a role
% alone, over the paper league's percepts, warns that these two never apply: so it
% is there; with asp/executive/ssl-b.lp beside the role they do.)
intention(getBall, pass(X)) :- freeWing(X), not pos(opArea, _, ball),
                               not pos(opPenArea, _, ball).
intention(getBall, shoot).
intention(commit, shoot) :- running(shoot).
intention(commit, pass(X)) :- running(pass(X)), wing(X).
