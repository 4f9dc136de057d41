% We have the ball in our own penalty area: the reactive rule clears it.
hasBall(me).
pos(myPenArea, center, me).
pos(middle, right, b1).
losing.
