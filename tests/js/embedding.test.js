"use strict";
// The generated JavaScript as a user's own Node program embeds it: an agent object of the
// program's with one method per action, contexts activated around option(), the folder loaded
// from a CommonJS or an ES module package. What a slip of the program's leads to is one clear
// error, the same rule as the generated Python's (autocop_cli/execution.py).

const test = require("node:test");
const assert = require("node:assert/strict");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const { spawnSync } = require("node:child_process");

const root = path.resolve(__dirname, "..", "..");
const folder = path.join(__dirname, "fixtures", "driving", "js");
const index = require(folder);
const lanes = index.modules.find((module) => module.name === "Context_60_0_1"); // steerLeft, steerRight

// The program's agent: its state follows the module's path unless `leaves` says otherwise;
// `extra` adds or replaces properties (undefined: removes one) before the module adapts it.
function agentOn(module, extra = {}) {
  const path = module.STEPS.map(([expected]) => expected);
  const agent = { calls: [], state: path[0], leaves: false };
  for (const [, method] of module.STEPS) {
    agent[method] = function () {
      this.calls.push(method);
      this.state = this.leaves ? ["off the path"] : path[this.calls.length] || path[0];
    };
  }
  for (const [name, value] of Object.entries(extra)) {
    if (value === undefined) {
      delete agent[name];
    } else {
      agent[name] = value;
    }
  }
  module.install(agent);
  return agent;
}

function option(module, agent) {
  module.context.activate();
  try {
    return agent.option();
  } finally {
    module.context.deactivate();
  }
}

test("STEPS and the expected state an interruption hands back are frozen all the way down", () => {
  for (const module of index.modules) {
    assert.ok(Object.isFrozen(module.STEPS));
    for (const step of module.STEPS) {
      assert.ok(Object.isFrozen(step) && Object.isFrozen(step[0]), `${module.name}: ${JSON.stringify(step)}`);
    }
  }
  const agent = agentOn(lanes, { leaves: true });
  const stopped = option(lanes, agent);
  assert.equal(stopped.reason, "state");
  assert.throws(() => {
    stopped.expected[0] = 99; // the program's own bookkeeping must not rewrite the module's path
  }, TypeError);
  assert.deepEqual(lanes.STEPS[1][0], [60, 1, 4]);
});

test("an agent without an action's method is told which method it lacks", () => {
  for (const missing of ["steerLeft", "steerRight"]) {
    const agent = agentOn(lanes, { [missing]: undefined });
    assert.throws(() => option(lanes, agent), {
      name: "TypeError",
      message: `the agent has no method ${missing}(), which this option calls: give it one method per action`,
    });
  }
});

test("interruptible is true, false or absent; any other value is an error, not a guess", () => {
  assert.equal(option(lanes, agentOn(lanes, { leaves: true, interruptible: false })), undefined);
  assert.equal(option(lanes, agentOn(lanes, { leaves: true, interruptible: true })).reason, "state");
  assert.equal(option(lanes, agentOn(lanes, { leaves: true })).reason, "state");
  for (const value of [0, 1, null, "", "no", [], {}]) {
    const agent = agentOn(lanes, { leaves: true, interruptible: value });
    assert.throws(() => option(lanes, agent), {
      name: "TypeError",
      message: `agent.interruptible must be true or false (or absent: true), got ${JSON.stringify(value)}`,
    });
    assert.deepEqual(agent.calls, ["steerLeft"]);
  }
});

test("worthContinuing is a function or absent; anything else is an error", () => {
  assert.equal(option(lanes, agentOn(lanes, { worthContinuing: null })), undefined);
  assert.equal(option(lanes, agentOn(lanes, { worthContinuing: () => false })).reason, "value");
  for (const value of [true, 0, "yes"]) {
    assert.throws(() => option(lanes, agentOn(lanes, { worthContinuing: value })), {
      name: "TypeError",
      message: `agent.worthContinuing must be a function of the next method (or absent), got ${JSON.stringify(value)}`,
    });
  }
});

test("an agent's state is an array, or null (the option stops); none, or another value, is an error", () => {
  const agent = agentOn(lanes);
  agent.steerLeft = function () {
    this.calls.push("steerLeft");
    this.state = null; // the program's "no state now"
  };
  assert.deepEqual(option(lanes, agent), { step: 1, expected: [60, 1, 4], observed: null, reason: "state" });
  for (const [label, value] of [["undefined", undefined], ['"60,1,4"', "60,1,4"], ["{}", {}]]) {
    const agent = agentOn(lanes);
    agent.steerLeft = function () {
      this.state = value;
    };
    assert.throws(() => option(lanes, agent), {
      name: "TypeError",
      message: `agent.state must be an array (the state, as in STATE) or null, got ${label}`,
    });
  }
});

// A context is its module's, one for the program: installed on two agents, its activation
// adapts both, and each runs the option on its own state (the first step is never checked:
// the program sensed the context on the agent it calls).
test("two agents installed, one context active: both are adapted, each runs on its own state", () => {
  const sensed = agentOn(lanes);
  const other = agentOn(lanes, { leaves: true }); // its world does not follow the path
  other.state = [10, 0, 4];
  lanes.context.activate();
  try {
    assert.equal(typeof other.option, "function");
    assert.equal(sensed.option(), undefined);
    assert.deepEqual(other.option(), { step: 1, expected: [60, 1, 4], observed: ["off the path"], reason: "state" });
  } finally {
    lanes.context.deactivate();
  }
  assert.deepEqual([sensed.calls, other.calls], [["steerLeft", "steerRight"], ["steerLeft"]]);
  assert.equal(other.option, undefined);
});

// An option runs its steps synchronously and reads the state right after each: an async action
// (or value hook) would hand back a promise before its work is done, and the option would
// judge a state that has not changed yet (or a promise, always true). It is one TypeError.
test("an action or worthContinuing that returns a promise is an error, not a step half-done", async () => {
  const pending = [];
  const agent = agentOn(lanes, {
    steerLeft: async function () {
      this.calls.push("steerLeft");
      pending.push(new Promise((resolve) => setImmediate(resolve)));
      await pending[pending.length - 1];
      this.state = [60, 1, 4];
    },
  });
  assert.throws(() => option(lanes, agent), {
    name: "TypeError",
    message:
      "agent.steerLeft() returned a promise: an option runs its steps one after the other, " +
      "synchronously, and reads agent.state right after each; give the agent synchronous methods",
  });
  assert.deepEqual(agent.calls, ["steerLeft"]);
  assert.equal(lanes.context.isActive(), false);
  for (const [label, hook] of [["async", async () => false], ["then", () => ({ then() {} })]]) {
    const hooked = agentOn(lanes, { worthContinuing: hook });
    assert.throws(() => option(lanes, hooked), {
      name: "TypeError",
      message: "agent.worthContinuing(\"steerRight\") returned a promise: return true or false, synchronously",
    }, label);
    assert.deepEqual(hooked.calls, ["steerLeft"], label);
  }
  await Promise.all(pending);
});

// Node reads a .js file as an ES module when the nearest package.json says "type": "module",
// and a .mjs file always; the generated folder says it is CommonJS, so it loads there too, by
// import or require, with its exports by name (Node reads them from the CommonJS source).
for (const [label, pkg, main] of [
  ['a package that says "type": "module"', { type: "module" }, "main.js"],
  ["a .mjs file of a package with no type", {}, "main.mjs"],
]) {
  test(`the folder loads from an ES module: ${label}`, () => {
    const host = fs.mkdtempSync(path.join(os.tmpdir(), "autocop-esm-"));
    try {
      fs.writeFileSync(path.join(host, "package.json"), JSON.stringify(pkg));
      fs.cpSync(folder, path.join(host, "adaptations"), { recursive: true });
      fs.mkdirSync(path.join(host, "node_modules"));
      fs.symlinkSync(path.join(root, "js"), path.join(host, "node_modules", "context-traits"));
      const program = [
        'import adaptations, { installAll, uninstallAll, modules } from "./adaptations/index.js";',
        "import { name, context, trait, STATE, ACTIONS, STEPS, install }",
        '  from "./adaptations/context_60_0_1.js";',
        'import { runSteps, frozenSteps } from "./adaptations/steps.js";',
        'import { createRequire } from "node:module";',
        'const required = createRequire(import.meta.url)("./adaptations");',
        "const agent = { state: modules[0].STATE };",
        "installAll(agent);",
        "uninstallAll(agent);",
        "console.log(modules.length, adaptations.modules === modules, required.modules === modules);",
        "const lanes = modules.find((module) => module.name === name);",
        "const named = { name, context, trait, STATE, ACTIONS, STEPS, install };",
        "console.log(Object.entries(named).every(([key, value]) => lanes[key] === value));",
        "console.log(typeof runSteps, typeof frozenSteps);",
      ].join("\n");
      fs.writeFileSync(path.join(host, main), program);
      const ran = spawnSync(process.execPath, [main], { cwd: host, encoding: "utf8" });
      assert.equal(ran.stderr, "");
      assert.equal(ran.stdout, `${index.modules.length} true true\ntrue\nfunction function\n`);
    } finally {
      fs.rmSync(host, { recursive: true, force: true });
    }
  });
}

// A program requires the folder by its path from any working directory; through a symbolic
// link Node loads the folder's real files (one module cache entry each) and looks for
// context-traits from their real place up, so a link to a folder outside the program's package
// finds none.
test("the folder loads from any working directory, and through a symbolic link from its real place", () => {
  const host = fs.realpathSync(fs.mkdtempSync(path.join(os.tmpdir(), "autocop-link-"))); // macOS: /tmp is a link
  try {
    const program = path.join(host, "program");
    fs.mkdirSync(path.join(program, "node_modules"), { recursive: true });
    fs.symlinkSync(path.join(root, "js"), path.join(program, "node_modules", "context-traits"));
    fs.cpSync(folder, path.join(program, "generated", "adaptations"), { recursive: true });
    fs.symlinkSync(path.join(program, "generated", "adaptations"), path.join(program, "adaptations"));
    fs.cpSync(folder, path.join(host, "outside"), { recursive: true });
    fs.symlinkSync(path.join(host, "outside"), path.join(program, "linked-outside"));
    const check = [
      `const linked = require(${JSON.stringify(path.join(program, "adaptations"))});`,
      `const real = require(${JSON.stringify(path.join(program, "generated", "adaptations"))});`,
      "console.log(linked.modules.length, linked === real);",
      `require(${JSON.stringify(path.join(program, "linked-outside"))});`,
    ].join("\n");
    const ran = spawnSync(process.execPath, ["-e", check], {
      cwd: os.tmpdir(),
      encoding: "utf8",
      env: { ...process.env, NODE_PATH: "" },
    });
    assert.equal(ran.stdout, `${index.modules.length} true\n`);
    assert.match(ran.stderr, /Error: Cannot find module 'context-traits'/);
    assert.match(ran.stderr, new RegExp(`- ${path.join(host, "outside", "context_40_0_1.js")}`));
  } finally {
    fs.rmSync(host, { recursive: true, force: true });
  }
});
