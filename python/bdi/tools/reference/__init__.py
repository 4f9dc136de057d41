"""The Prolog reference semantics (specs/reference.pl): ``translate`` (an agent's rules to
Prolog), ``process`` (one persistent swipl process) and ``compare`` (the ASP engine against
the reference, cycle by cycle)."""
