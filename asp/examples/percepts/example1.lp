% The situation of Example 1 / Figure 2 (phi_1 of Example 2, typos fixed as in
% specs/paper-examples.md): our teammate b1 carries the ball on the right of the
% middle field, we are on its left, and we are losing 0-2.
hasBall(b1).
pos(middle, right, b1).
pos(middle, left, me).
pos(middle, left, y1).
pos(opPenArea, center, y2).
losing.
