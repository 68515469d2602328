"""autocop: learn context-oriented adaptations from execution traces (Auto-COP).

The pipeline, one module per stage, each stage importing only earlier ones:

    cop/      the context-oriented programming runtime the generated code runs on
    sims/     the environments (bundled driving and warehouse simulators, Gymnasium, user classes)
    agent     tabular Q-learning over atomic actions: the baseline and the trace producer
    traces/   trace rows: the format, reading (JSONL, CSV, foreign logs) and writing
    record    run the agent in a simulator and write its trace
    mining    trace rows -> candidate options per state
    learning  options + simulator -> SMDP Q-values -> adaptations
    codegen/  adaptations -> Python modules and Context Traits JavaScript
    runtime/  load generated modules (hot reload), run the control loop, evaluate
    online    the continuous loop of the paper's Listing 1
    demo      the main job: every stage end to end
    cli       the `autocop` command, a thin layer over the functions above
"""

__version__ = "0.1.0"
