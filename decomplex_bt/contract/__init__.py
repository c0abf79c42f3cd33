"""The contract layer: every type that crosses a package boundary or the wire.

Each module holds one concept with its JSON encoding beside it, and imports
nothing else of decomplex_bt (only the standard library and what a type's
encoding needs), so that language, planning, behaviour trees, the world,
transport and the application all depend on this layer and never on each
other's internals:

- :mod:`.errors`: the project's exception types;
- :mod:`.interpretation`: Task, Argument, ControlFlowGraph, Interpretation;
- :mod:`.plan`: Action, TaskPlan, PlanNode, ExecutionPlan;
- :mod:`.world`: the world file (WorldModel) and where worlds are found;
- :mod:`.keys`: the Zenoh key space of one robot;
- :mod:`.sink`: EventSink, where a run's events are recorded.
"""
