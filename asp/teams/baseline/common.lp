% =============================================================================
% The baseline team: a yardstick to play against. Every field player chases the
% ball and pushes it at the opponent goal; the goalkeeper tracks the ball.
% =============================================================================
#include "../../executive/sensorial.lp".
#include "../common/field.lp".
