"use strict";
// What a program that makes agents as it goes and drops them (one per episode, per vehicle)
// pays at each step of the agent it keeps, in microseconds per activate + option() +
// deactivate, and the heap it holds, as the dropped agents pile up.
//
//     node --expose-gc benchmarks/js_dropped_agents.js [DROPPED,...] [STEPS]
//
// The generated driving folder (generated/driving/js, 16 contexts) is installed on one kept
// agent and on DROPPED more agents, which the program drops at once; the event loop turns
// between batches of 100 (a WeakRef holds its object for the rest of the task that made it),
// then the garbage collector runs and the kept agent runs Context_60_0_1's option STEPS times.
// Each row adds to the agents dropped before it.

const path = require("node:path");

const folder = path.resolve(__dirname, "..", "generated", "driving", "js");
const { modules, installAll } = require(folder);
const lanes = modules.find((module) => module.name === "Context_60_0_1");
const dropped = (process.argv[2] || "0,100,1000,3000,10000").split(",").map(Number);
const steps = Number(process.argv[3] || 200);

class Car {
  constructor() {
    this.state = [60, 0, 1];
  }
  straight() {}
  slowDown() {}
  speedUp() {}
  steerLeft() {
    this.state = [60, 1, 4];
  }
  steerRight() {
    this.state = [60, 0, 4];
  }
}

const turn = () => new Promise((resolve) => setImmediate(resolve));

async function main() {
  if (typeof global.gc !== "function") {
    console.error("error: run it as node --expose-gc benchmarks/js_dropped_agents.js");
    process.exit(2);
  }
  const kept = new Car();
  installAll(kept);
  let total = 0;
  console.log(`Node ${process.version}, ${modules.length} contexts, ${steps} steps per row`);
  for (const count of dropped) {
    for (let i = 0; i < count; i++) {
      installAll(new Car());
      if (i % 100 === 99) {
        await turn();
      }
    }
    total += count;
    await turn();
    global.gc();
    await turn();
    const start = process.hrtime.bigint();
    for (let i = 0; i < steps; i++) {
      kept.state = [60, 0, 1];
      lanes.context.activate();
      try {
        kept.option();
      } finally {
        lanes.context.deactivate();
      }
    }
    const micros = Number(process.hrtime.bigint() - start) / steps / 1000;
    const heap = process.memoryUsage().heapUsed / 1e6;
    console.log(
      `  ${String(total).padStart(6)} dropped agents: ${micros.toFixed(1).padStart(9)} us a step, ` +
        `heap ${heap.toFixed(1)} MB`,
    );
  }
}

main();
