% =============================================================================
% What the Small Size League's Division B adds to the sensorial sub-layer's
% interface (asp/executive/sensorial.lp; specs/executive.md, "Leagues"). A match
% in the league loads this file with every agent, beside its role file:
% six robots a side instead of four, and the referee's state of play.
% =============================================================================

% ---- Domains (strict information) --------------------------------------------
% Two more teammates and opponents, by shirt number.
teamMate(t4; t5).
opponent(o4; o5).

%* gameStateName(S): the referee's states of play, as the team sees them:
   halt (nobody moves), stop (keep 0.5 m from the ball, move slowly), running
   (normal play), our or their kick-off, our or their free kick. *%
gameStateName(halt; stop; running; ourKickoff; theirKickoff; ourFreeKick; theirFreeKick).

% ---- Basic information ---------------------------------------------------------
%* gameState(S): the referee's state of play now. *%
#external gameState(S) : gameStateName(S).

% ---- Admissible perceptions ----------------------------------------------------
% Exactly one state of play.
:- not gameState(_).
:- #count { S : gameState(S) } > 1.

% ---- Beliefs every team may use ------------------------------------------------
%* mayPlay: we may play the ball now (play is running, or the restart is ours). *%
mayPlay :- gameState(running).
mayPlay :- gameState(ourKickoff).
mayPlay :- gameState(ourFreeKick).
