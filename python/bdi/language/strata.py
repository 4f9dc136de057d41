"""The belief dependency graph, and what it says: stratification and recursion.

The graph has an edge from each head predicate of an inference rule to every predicate of its
body; an edge is negative for a ``not`` literal or any atom inside an aggregate or a condition
(conservatively: those are not monotone). A cycle through a negative edge means the belief base
may have no or several stable models (it is not stratified); a predicate on any cycle is
recursive (the Prolog reference tables it).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import Diagnostic, Location, error
from .rules import AgentProgram
from .syntax import Signature, body_atoms


@dataclass(frozen=True)
class Edge:
    target: Signature
    positive: bool
    location: Location


class DependencyGraph:
    """The dependencies between the belief predicates of one program."""

    def __init__(self, program: AgentProgram) -> None:
        self.edges: dict[Signature, list[Edge]] = {}
        for rule in program.beliefs:
            for head in rule.heads:
                for use in body_atoms(rule.node.body):
                    self.edges.setdefault(head, []).append(
                        Edge(use.signature, use.positive, use.location))
        self.components = strongly_connected(
            {head: [e.target for e in edges] for head, edges in self.edges.items()})

    def recursive(self) -> set[Signature]:
        """The predicates on a cycle of dependencies (of any polarity)."""
        found: set[Signature] = set()
        for component in self.components:
            for head in component:
                if len(component) > 1 or any(e.target == head for e in self.edges.get(head, [])):
                    found.add(head)
        return found

    def negative_cycles(self) -> list[Diagnostic]:
        """One error per cycle through negation, at its first negative step."""
        found: list[Diagnostic] = []
        for component in self.components:
            negative = sorted((e.location, head, e.target) for head in component
                              for e in self.edges.get(head, [])
                              if not e.positive and e.target in component)
            for where, head, target in negative[:1]:
                cycle = self._path(target, head, component)
                path = " -> ".join(f"{n}/{a}" for n, a in [head, *cycle])
                found.append(error(
                    "unstratified",
                    f"negation through a cycle: {path} (the negative step is "
                    f"{head[0]}/{head[1]} -> not {target[0]}/{target[1]}); the belief base "
                    "must be stratified to have exactly one stable model",
                    where,
                ))
        return found

    def _path(self, start: Signature, goal: Signature, component: set[Signature],
              ) -> list[Signature]:
        """A shortest path start -> ... -> goal inside one component (breadth first)."""
        previous: dict[Signature, Signature | None] = {start: None}
        queue = [start]
        while queue:
            node = queue.pop(0)
            if node == goal:
                break
            for edge in self.edges.get(node, []):
                w = edge.target
                if w in component and w not in previous:
                    previous[w] = node
                    queue.append(w)
        path: list[Signature] = []
        step: Signature | None = goal
        while step is not None:
            path.append(step)
            step = previous.get(step)
        return list(reversed(path))


def stratification(program: AgentProgram) -> list[Diagnostic]:
    """Errors for negation through a cycle of belief predicates (not stratified)."""
    return DependencyGraph(program).negative_cycles()


def strongly_connected(edges: dict[Signature, list[Signature]]) -> list[set[Signature]]:
    """Tarjan's strongly connected components, iteratively (deep programs would exhaust
    Python's stack), in reverse topological order: a component comes after every component
    it depends on."""
    index: dict[Signature, int] = {}
    low: dict[Signature, int] = {}
    stack: list[Signature] = []
    on_stack: set[Signature] = set()
    components: list[set[Signature]] = []
    counter = 0

    def visit(node: Signature) -> None:
        nonlocal counter
        index[node] = low[node] = counter
        counter += 1
        stack.append(node)
        on_stack.add(node)

    for root in list(edges):
        if root in index:
            continue
        visit(root)
        work = [(root, iter(edges.get(root, [])))]
        while work:
            node, it = work[-1]
            advanced = False
            for w in it:
                if w not in index:
                    visit(w)
                    work.append((w, iter(edges.get(w, []))))
                    advanced = True
                    break
                if w in on_stack:
                    low[node] = min(low[node], index[w])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component: set[Signature] = set()
                while True:
                    w = stack.pop()
                    on_stack.discard(w)
                    component.add(w)
                    if w == node:
                        break
                components.append(component)
    return components
