"""Grounding and planning: from a control flow graph to an ExecutionPlan (PDDL, pyperplan)."""
