% =============================================================================
% The agent of the paper's Examples 2, 4 and 6 (Gottifredi et al. 2010, sec. 4),
% written in the rule language. The sketches in the paper have typos and gaps;
% every fix made here is listed, with its reason, in specs/paper-examples.md.
%
% `bdi check` finds no errors and three warnings, all true of the paper's sketch
% and kept on purpose, so that the agent stays the paper's:
% - idle-percept: with nobody perceived (or no ball holder) no desire is
%   justified and nothing is selected; the running plan then goes on (sec. 4.4).
% - unreachable-desire-intention, attack: with the ball and losing, but our own
%   position not perceived, neither shoot nor dribbleTo (which need pos/3 of me)
%   nor goto (which needs a teammate's position) applies.
% - unreachable-desire-intention, defend: an opponent has the ball and no
%   teammate's position is perceived, so there is no defensiveZone to go to.
% =============================================================================

% ---- The field (strict information) ----------------------------------------
% Zones from our penalty area to theirs, and the three lanes of the field.
zone(myPenArea; myArea; middle; opArea; opPenArea).
dir(left; center; right).
robot(me; b1; y1; y2).

% - oppositeDir/2 -------------------------------------------------------------
% The lane on the other side of the field.
oppositeDir(left, right).
oppositeDir(right, left).
oppositeDir(center, center).

% ---- Sensed information (phi, Example 2) -----------------------------------
%* hasBall(R): robot R has the ball. *%
#external hasBall(R) : robot(R).
%* pos(Z, D, R): robot R is in zone Z, lane D. *%
#external pos(Z, D, R) : zone(Z), dir(D), robot(R).
%* losing: our team is behind in the score. *%
#external losing.

% ---- Admissible perceptions --------------------------------------------------
% At most one robot has the ball, and each robot is in at most one place.
:- hasBall(X), hasBall(Y), X != Y.
:- pos(Z, D, R), pos(Z2, D2, R), (Z, D) != (Z2, D2).

% ---- Strict information (pi, Example 2) ------------------------------------
teamMate(b1).
opponent(y1).
opponent(y2).

% ---- Inference rules (delta, Example 2) ------------------------------------
% - offensiveZone/2 -----------------------------------------------------------
% Attack toward the opponent penalty area, in the lane of a teammate.
offensiveZone(opPenArea, Dir) :- teamMate(X), pos(Zone, Dir, X).

% - defensiveZone/2 -----------------------------------------------------------
% Defend the zone of a teammate, covering the lane opposite to it.
defensiveZone(Zone, ODir) :- teamMate(X), pos(Zone, Dir, X), oppositeDir(Dir, ODir).

% - blocked/1 -----------------------------------------------------------------
% We are blocked when an opponent shares our place.
blocked(me) :- pos(Zone, Dir, me), pos(Zone, Dir, X), opponent(X).

% ---- Desire rules (Example 4) ----------------------------------------------
desire(attack, 20) :- hasBall(me), losing.
desire(attack, 15) :- hasBall(X), teamMate(X), losing.
desire(defend, 5)  :- hasBall(X), teamMate(X).
desire(defend, 20) :- hasBall(X), opponent(X).

% ---- Intention rules (Example 6) -------------------------------------------
intention(attack, shoot)                 :- hasBall(me), pos(opPenArea, Dir, me).
intention(attack, dribbleTo(opPenArea, Dir)) :- hasBall(me), pos(_, Dir, me).
intention(attack, goto(Zone, Dir))       :- offensiveZone(Zone, Dir).
intention(defend, goto(Zone, Dir))       :- defensiveZone(Zone, Dir).

% ---- Reactive rule (Example 6) ---------------------------------------------
% With the ball in our own penalty area, clear it at once.
reaction(clear) :- pos(myPenArea, X, me), hasBall(me).
