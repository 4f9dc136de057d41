% =============================================================================
% The wall team: a reference opponent that holds its places and clears. Each
% field player owns a cell of the field (its role file says which, as
% `#const myZone` and `myLane`); it goes for the ball only when the ball is in
% its own cell or next to it, and then clears it up the field, or shoots when it
% is already in the opponent half. Otherwise it stands in its cell. The
% goalkeeper is the paper team's. Every role includes this file.
% =============================================================================
#include "../../executive/sensorial.lp".
#include "../common/field.lp".

% ---- Beliefs -----------------------------------------------------------------
% - ourHalf/1, theirHalf/1: the bands of each half (the middle band in neither).
ourHalf(myPenArea; myArea).
theirHalf(opArea; opPenArea).
% - ballInPlay/0: the ball is seen, and not only remembered.
ballInPlay :- seen(ball), not lost(ball).
% - inMyCell/0: the ball is in this player's cell, or in a band next to it in its
%   lane.
inMyCell :- pos(myZone, myLane, ball).
inMyCell :- pos(Z, myLane, ball), ahead(Z, myZone).
inMyCell :- pos(Z, myLane, ball), ahead(myZone, Z).
% - ballInTheirHalf/0
ballInTheirHalf :- pos(Z, _, ball), theirHalf(Z).

% ---- Desires -------------------------------------------------------------------
% The ball in my cell (or near me): play it. Otherwise: hold my cell.
desire(play, 20) :- ballInPlay, inMyCell.
desire(play, 19) :- ballInPlay, ballDist(me, near).
desire(hold, 2).

% ---- Intentions ------------------------------------------------------------------
intention(play, shoot) :- ballInTheirHalf.
intention(play, clear) :- not ballInTheirHalf.
intention(hold, goto(myZone, myLane)).

% ---- Commitment and reaction ------------------------------------------------------
% A ball plan goes on while it still makes sense (the ball in my cell for a shot,
% not yet in their half for a clearance). (`bdi check` warns that commit is
% justified where none of its intentions applies: whenever no ball plan runs.)
desire(commit, 24) :- ballInPlay.
intention(commit, shoot) :- running(shoot), inMyCell.
intention(commit, clear) :- running(clear), not ballInTheirHalf.
reaction(clear) :- pos(myPenArea, _, me), hasBall(me).
