"use strict";
// Cost of a call through the Context Traits runtime in js/, in nanoseconds per call (best of
// several repeats). The original library was measured at ~950 ns with one adaptation and
// proceed on Node 20.
//
//     node benchmarks/js_dispatch.js [CALLS] [REPEATS]
//
// Each figure times CALLS calls of agent.drive(1) with process.hrtime.bigint and keeps the
// fastest of REPEATS; the loop's own cost is in every figure alike.

const { Context, Trait } = require("context-traits");

const calls = Number(process.argv[2] || 1000000);
const repeats = Number(process.argv[3] || 5);

function perCallNs(agent) {
  let best = Infinity;
  let sink = 0;
  for (let r = 0; r < repeats; r++) {
    const start = process.hrtime.bigint();
    for (let i = 0; i < calls; i++) {
      sink += agent.drive(1);
    }
    best = Math.min(best, Number(process.hrtime.bigint() - start) / calls);
  }
  if (sink === -1) {
    console.log(sink); // keeps the calls from being optimised away
  }
  return best;
}

function makeAgent() {
  return { drive(speed) { return speed; } };
}

const figures = [];
figures.push(["plain method, never adapted", perCallNs(makeAgent())]);

const idle = makeAgent();
new Context({ name: "Idle" }).adapt(idle, Trait({ drive: function () { return this.proceed(); } }));
figures.push(["adapted, no context active (base method traced)", perCallNs(idle)]);

const one = makeAgent();
const ctx = new Context({ name: "One" });
ctx.adapt(one, Trait({ drive: function () { return this.proceed(); } }));
ctx.activate();
figures.push(["one active variation calling proceed()", perCallNs(one)]);

const two = makeAgent();
const outer = new Context({ name: "Outer" });
const inner = new Context({ name: "Inner" });
outer.adapt(two, Trait({ drive: function (speed) { return this.proceed(speed + 1); } }));
inner.adapt(two, Trait({ drive: function () { return this.proceed(); } }));
outer.activate();
inner.activate();
figures.push(["two active variations, each calling proceed()", perCallNs(two)]);

const toggled = makeAgent();
const sensed = new Context({ name: "Sensed" });
sensed.adapt(toggled, Trait({ option: function () { return 1; } }));
let best = Infinity;
for (let r = 0; r < repeats; r++) {
  const n = Math.max(1, Math.floor(calls / 100));
  const start = process.hrtime.bigint();
  for (let i = 0; i < n; i++) {
    sensed.activate();
    toggled.option();
    sensed.deactivate();
  }
  best = Math.min(best, Number(process.hrtime.bigint() - start) / n);
}
figures.push(["activate + option() + deactivate (the runtime's step)", best]);

console.log(`Context Traits runtime (js/), Node ${process.version}, ${calls} calls, best of ${repeats}`);
for (const [label, ns] of figures) {
  console.log(`  ${label.padEnd(56)} ${ns.toFixed(1).padStart(8)} ns/call`);
}
