% A baseline field player: go for the ball and shoot, whatever happens.
#include "../common.lp".

desire(play, 1).
intention(play, shoot).
