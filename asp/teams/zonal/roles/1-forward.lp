% The forward: contests every ball in play, shooting at goal; with no ball in
% sight it waits at the centre.
#include "../common.lp".

desire(chase, 20) :- ballInPlay.
intention(chase, shoot).
intention(commit, shoot) :- running(shoot).
desire(wait, 1).
intention(wait, goto(middle, center)).
