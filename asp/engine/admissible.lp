% =============================================================================
% Admissible perceptions.
%
% An agent's integrity constraints say which percepts can occur. The engine turns
% reporting on, so that a violated constraint is named in the model instead of
% leaving no model; without it (the stock clingo application, the checker's
% enumeration of percepts) the constraints hold as written.
% =============================================================================

%*
#_report_inadmissible
When true, a violated admissible-perception constraint is reported through
_inadmissible/2 rather than enforced.
*%
#external _report_inadmissible.

:- _inadmissible(_, _), not _report_inadmissible.
