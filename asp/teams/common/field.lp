% =============================================================================
% Strict information every team agent shares beside the sensorial sub-layer's
% domains (asp/executive/sensorial.lp): how the zones and lanes relate.
% =============================================================================

% - ahead/2 -------------------------------------------------------------------
% Zone A is the next band toward the opponent goal from zone B.
ahead(myArea, myPenArea). ahead(middle, myArea). ahead(opArea, middle).
ahead(opPenArea, opArea).

% - oppositeLane/2 ------------------------------------------------------------
oppositeLane(left, right). oppositeLane(right, left). oppositeLane(center, center).
