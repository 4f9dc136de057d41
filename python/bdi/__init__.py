"""BDI deliberation for soccer robots, in Answer Set Programming with clingo.

The deliberative layer of the architecture in Gottifredi et al., "A BDI Architecture for High
Level Robot Deliberation" (2010): an agent's belief base, desire rules and intention rules
(``.lp`` files, specs/language.md) compile to one ASP program that clingo grounds once and
solves every deliberation cycle (specs/semantics.md).
"""

__version__ = "0.1.0"
