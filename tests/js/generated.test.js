"use strict";
// The JavaScript that `autocop generate --lang js` writes, run on the Context Traits runtime:
// the fixtures in tests/js/fixtures/<sim>/js (kept current by tests/test_codegen_golden.py) and
// every committed generated/<sim>/js.

const test = require("node:test");
const assert = require("node:assert/strict");
const fs = require("node:fs");
const os = require("node:os");
const path = require("node:path");
const { spawnSync } = require("node:child_process");
const cop = require("context-traits");

const root = path.resolve(__dirname, "..", "..");
const fixtures = path.join(__dirname, "fixtures");

function generatedFolders() {
  const folders = [];
  for (const base of [fixtures, path.join(root, "generated")]) {
    if (!fs.existsSync(base)) {
      continue;
    }
    for (const sim of fs.readdirSync(base).sort()) {
      const folder = path.join(base, sim, "js");
      if (fs.existsSync(path.join(folder, "index.js"))) {
        folders.push(folder);
      }
    }
  }
  return folders;
}

function camelCase(action) {
  return action.replace(/_+([a-z0-9])/g, (_, letter) => letter.toUpperCase());
}

// An agent whose atomic actions record their calls; `option` is what the contexts adapt. Its
// state follows a script: the i-th call sets `state` to `script[i]` (what the world does).
function recordingAgent(methods) {
  const calls = [];
  const agent = { calls, script: [], state: undefined };
  for (const method of methods) {
    agent[method] = function () {
      this.state = this.script[calls.length];
      calls.push(method);
    };
  }
  return agent;
}

// Run one module's option() on `agent` with its state following the module's path (the state
// expected before each step after the first), but for what `world(i, expected)` changes.
function runOption(module, agent, world = (i, expected) => expected) {
  const path = module.STEPS.map(([expected]) => expected);
  agent.calls.length = 0;
  agent.state = path[0];
  agent.script = path.slice(1).map((expected, i) => world(i + 1, expected));
  module.context.activate();
  try {
    return agent.option();
  } finally {
    module.context.deactivate();
  }
}

// What option() must call: the actions in order, an adaptation's own actions in its place.
function expectedCalls(byName, actions) {
  return actions.flatMap((action) =>
    byName.has(action) ? expectedCalls(byName, byName.get(action).ACTIONS) : [camelCase(action)],
  );
}

test("the driving fixture runs the paper's options", () => {
  const index = require(path.join(fixtures, "driving", "js"));
  const agent = recordingAgent(["straight", "slowDown", "speedUp", "steerLeft", "steerRight"]);
  index.installAll(agent);
  const byName = new Map(index.modules.map((module) => [module.name, module]));
  const run = (name) => {
    assert.equal(runOption(byName.get(name), agent), undefined);
    return agent.calls.slice();
  };
  assert.deepEqual(run("Context_60_0_1"), ["steerLeft", "steerRight"]);
  assert.deepEqual(run("Context_50_0_1"), ["steerLeft", "speedUp", "steerRight"]);
  assert.deepEqual(run("Context_40_0_1"), ["speedUp", "steerLeft", "speedUp", "steerRight"]);
  assert.equal(agent.option, undefined);
});

test("the warehouse fixture delivers with one option", () => {
  const index = require(path.join(fixtures, "warehouse", "js"));
  const agent = recordingAgent(["north", "south", "east", "west", "pickup", "dropoff"]);
  index.installAll(agent);
  const module = index.modules.find((m) => m.name === "Context_2_3_false");
  assert.deepEqual(module.STATE, [2, 3, false]);
  assert.deepEqual(module.STEPS[1], [[3, 3, false], "west"]);
  assert.equal(runOption(module, agent), undefined);
  assert.deepEqual(agent.calls, ["south", "west", "west", "south", "dropoff"]);
});

// The original library (tagae/context-traits: not on npm, built from its CoffeeScript sources
// with its dependencies, traits@0.4.0 and underscore, beside the built file): set
// CONTEXT_TRAITS_ORIGINAL to the built file and every folder is also checked on it, loaded
// from a copy of the folder whose "context-traits" is the original.
const original = process.env.CONTEXT_TRAITS_ORIGINAL;

function onOriginal(folder) {
  const copy = fs.mkdtempSync(path.join(os.tmpdir(), "autocop-original-"));
  fs.cpSync(folder, path.join(copy, "js"), { recursive: true });
  const shim = path.join(copy, "node_modules", "context-traits");
  fs.mkdirSync(shim, { recursive: true });
  fs.writeFileSync(path.join(shim, "index.js"), `module.exports = require(${JSON.stringify(path.resolve(original))});\n`);
  return path.join(copy, "js");
}

const runtimes = [["js/", (folder) => folder, cop]];
if (original) {
  runtimes.push(["original Context Traits", onOriginal, require(path.resolve(original))]);
}

for (const [runtime, place, cop] of runtimes) for (const generated of generatedFolders()) {
  const folder = place(generated);
  const label = `${path.relative(root, generated)} on ${runtime}`;
  // Where the original differs (docs/commands/generate.md): it names a context made with { name } by that object,
  // leaves a withdrawn method in place, and lets the same trait adapt an object again.
  const ours = runtime === "js/";

  test(`${label}: every module is a context, a trait and an association`, () => {
    const index = require(folder);
    assert.ok(index.modules.length > 0 || label.startsWith("generated"));
    for (const module of index.modules) {
      const tokens = module.STATE.map((v) => (v === true ? "true" : v === false ? "false" : String(v)));
      assert.equal(module.name, `Context_${tokens.join("_").replace(/-/g, "m")}`);
      assert.ok(module.context instanceof cop.Context);
      if (ours) {
        assert.equal(module.context.name(), module.name);
      }
      assert.equal(typeof module.trait.option.value, "function");
      assert.ok(Object.isFrozen(module.STATE) && Object.isFrozen(module.ACTIONS));
    }
  });

  test(`${label}: option() runs the actions in order, only while the context is active`, () => {
    const index = require(folder);
    const byName = new Map(index.modules.map((module) => [module.name, module]));
    const methods = new Set();
    for (const module of index.modules) {
      expectedCalls(byName, module.ACTIONS).forEach((method) => methods.add(method));
    }
    const agent = recordingAgent(methods);
    index.installAll(agent);
    for (const module of index.modules) {
      if (ours) {
        assert.equal(agent.option, undefined);
      }
      assert.equal(runOption(module, agent), undefined);
      assert.deepEqual(agent.calls, expectedCalls(byName, module.ACTIONS));
      assert.deepEqual(module.STEPS.map(([, method]) => method), agent.calls);
    }
    if (ours) {
      assert.throws(() => index.installAll(agent), /already adapted/); // the original allows it
    }
  });

  test(`${label}: uninstallAll undoes installAll: the agent is as it was, and installs again`, (t) => {
    if (!ours) {
      t.skip("the original Context Traits has no unadapt");
      return;
    }
    const index = require(folder);
    const byName = new Map(index.modules.map((module) => [module.name, module]));
    const methods = new Set(index.modules.flatMap((module) => expectedCalls(byName, module.ACTIONS)));
    const agent = recordingAgent(methods);
    const own = Object.fromEntries(Object.entries(agent));
    index.installAll(agent);
    index.uninstallAll(agent);
    assert.deepEqual(Object.fromEntries(Object.entries(agent)), own);
    for (const module of index.modules) {
      module.context.activate();
      assert.equal(agent.option, undefined); // no longer adapted
      module.context.deactivate();
    }
    const [first] = index.modules;
    assert.throws(() => first.context.unadapt(agent, first.trait), /does not adapt that object/);
    index.installAll(agent);
    for (const module of index.modules) {
      assert.equal(runOption(module, agent), undefined);
      assert.deepEqual(agent.calls, expectedCalls(byName, module.ACTIONS));
    }
    index.uninstallAll(agent);
  });

  test(`${label}: option() stops where the world leaves its path, unless told not to`, () => {
    const index = require(folder);
    const byName = new Map(index.modules.map((module) => [module.name, module]));
    const methods = new Set(index.modules.flatMap((module) => expectedCalls(byName, module.ACTIONS)));
    const agent = recordingAgent(methods);
    index.installAll(agent);
    for (const module of index.modules) {
      const calls = expectedCalls(byName, module.ACTIONS);
      const off = ["off the path"];
      for (let k = 1; k < calls.length; k++) {
        const stopped = runOption(module, agent, (i, expected) => (i === k ? off : expected));
        assert.deepEqual(agent.calls, calls.slice(0, k));
        assert.deepEqual(stopped, { step: k, expected: module.STEPS[k][0], observed: off, reason: "state" });
      }
      for (let k = 1; k < calls.length; k++) {
        let asked = 0; // the value hook is asked before each step after the first
        agent.worthContinuing = (method) => {
          assert.equal(method, calls[++asked]);
          return asked < k;
        };
        const stopped = runOption(module, agent);
        assert.deepEqual(agent.calls, calls.slice(0, k));
        assert.equal(stopped.step, k);
        assert.equal(stopped.reason, "value");
      }
      delete agent.worthContinuing;
      agent.interruptible = false; // --no-interrupt: every step, whatever the state
      assert.equal(runOption(module, agent, () => off), undefined);
      assert.deepEqual(agent.calls, calls);
      delete agent.interruptible;
    }
  });

  test(`${label}: with two contexts active the youngest one's option runs`, (t) => {
    const index = require(folder);
    if (index.modules.length < 2) {
      t.skip("fewer than two adaptations");
      return;
    }
    const [first, second] = index.modules;
    const byName = new Map(index.modules.map((module) => [module.name, module]));
    const agent = recordingAgent(new Set([...expectedCalls(byName, first.ACTIONS), ...expectedCalls(byName, second.ACTIONS)]));
    first.install(agent);
    second.install(agent);
    second.context.activate();
    try {
      runOption(first, agent);
    } finally {
      second.context.deactivate();
    }
    assert.deepEqual(agent.calls, expectedCalls(byName, first.ACTIONS));
  });
}

// The generator itself (Python) must refuse hostile names before writing anything. It needs a
// Python with autocop: the README's test command runs this in the virtual environment it
// installed (PYTHON names another); without one the test fails, it is not skipped.
test("a hostile action name is rejected and no JavaScript is written", () => {
  const python = process.env.PYTHON || "python";
  const probe = spawnSync(python, ["-m", "autocop_cli", "--version"], { encoding: "utf8" });
  assert.equal(probe.status, 0, `no Python with autocop (${python}): activate the virtual environment or set PYTHON`);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "autocop-hostile-"));
  const source = fs.readFileSync(path.join(fixtures, "driving", "adaptations.yaml"), "utf8");
  const hostile = "x(); require('child_process').execSync('touch pwned')";
  fs.writeFileSync(path.join(dir, "adaptations.yaml"), source.replace("[steer_left, steer_right]", `[steer_left, ${JSON.stringify(hostile)}]`));
  const out = path.join(dir, "js");
  const result = spawnSync(python, ["-m", "autocop_cli", "generate", path.join(dir, "adaptations.yaml"), "--lang", "js", "-o", out], { encoding: "utf8" });
  assert.equal(result.status, 1);
  assert.match(result.stderr, /^error: .*adaptations\.yaml:\d+: field 'adaptations\[2\]\.actions\[1\]'/);
  assert.equal(result.stderr.trim().split("\n").length, 1);
  assert.equal(fs.existsSync(out), false);
  fs.rmSync(dir, { recursive: true });
});
