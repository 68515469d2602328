"use strict";
// The Context Traits runtime in js/ (required by its package name, as generated code does):
// activation counting, youngest activation first, proceed, the duplicate-property error.

const test = require("node:test");
const assert = require("node:assert/strict");
const { spawnSync } = require("node:child_process");
const cop = require("context-traits");
const { Context, Trait } = cop;

function makeAgent(log) {
  return {
    speed: 0,
    greet(who) {
      log.push(`base:${who}`);
      return `hello ${who}`;
    },
  };
}

test("a variation is in force only while its context is active", () => {
  const log = [];
  const agent = makeAgent(log);
  const ctx = new Context({ name: "Polite" });
  ctx.adapt(agent, Trait({ greet: function (who) { return `good day ${who}`; } }));
  assert.equal(agent.greet("ann"), "hello ann");
  ctx.activate();
  assert.equal(agent.greet("ann"), "good day ann");
  ctx.deactivate();
  assert.equal(agent.greet("ann"), "hello ann");
});

test("activations are counted: only the last deactivate withdraws, one more throws", () => {
  const agent = makeAgent([]);
  const ctx = new Context({ name: "Counted" });
  ctx.adapt(agent, Trait({ greet: function () { return "adapted"; } }));
  ctx.activate();
  ctx.activate();
  ctx.deactivate();
  assert.equal(ctx.isActive(), true);
  assert.equal(agent.greet("x"), "adapted");
  ctx.deactivate();
  assert.equal(ctx.isActive(), false);
  assert.equal(agent.greet("x"), "hello x");
  assert.throws(() => ctx.deactivate(), {
    message: "Cannot deactivate inactive context Counted: every deactivate() must pair with an earlier activate()",
  });
});

test("the youngest activation runs first; re-activating makes a context young again", () => {
  const agent = makeAgent([]);
  const older = new Context({ name: "Older" });
  const younger = new Context({ name: "Younger" });
  older.adapt(agent, Trait({ greet: function () { return "older"; } }));
  younger.adapt(agent, Trait({ greet: function () { return "younger"; } }));
  older.activate();
  younger.activate();
  assert.equal(agent.greet(), "younger");
  older.activate(); // nested: counted, not re-stamped
  assert.equal(agent.greet(), "younger");
  older.deactivate();
  older.deactivate();
  older.activate();
  assert.equal(agent.greet(), "older");
  younger.deactivate();
  assert.equal(agent.greet(), "older");
  older.deactivate();
  assert.equal(agent.greet("z"), "hello z");
});

test("proceed() calls the next older variation, then the base method", () => {
  const log = [];
  const agent = makeAgent(log);
  const outer = new Context({ name: "Outer" });
  const inner = new Context({ name: "Inner" });
  outer.adapt(agent, Trait({ greet: function (who) { log.push("outer"); return `[${this.proceed()}]`; } }));
  inner.adapt(agent, Trait({ greet: function (who) { log.push("inner"); return `(${this.proceed(who.toUpperCase())})`; } }));
  outer.activate();
  inner.activate();
  assert.equal(agent.greet("bo"), "([hello BO])");
  assert.deepEqual(log, ["inner", "outer", "base:BO"]);
  inner.deactivate();
  outer.deactivate();
});

test("proceed from the base method or outside any adaptation throws", () => {
  const agent = {
    greet() { return this.proceed(); },
  };
  const ctx = new Context({ name: "Thin" });
  ctx.adapt(agent, Trait({ greet: function () { return `thin ${this.proceed()}`; } }));
  assert.throws(() => agent.greet(), /Cannot proceed further/);
  assert.throws(() => agent.proceed(), /Proceed must be called from an adaptation/);
});

test("an exception propagates and leaves the chain intact", () => {
  const agent = makeAgent([]);
  const ctx = new Context({ name: "Failing" });
  let fail = true;
  ctx.adapt(agent, Trait({
    greet: function (who) {
      if (fail) {
        throw new Error("boom");
      }
      return `ok ${this.proceed()}`;
    },
  }));
  ctx.activate();
  assert.throws(() => agent.greet("a"), /boom/);
  fail = false;
  assert.equal(agent.greet("a"), "ok hello a");
  assert.equal(ctx.manager.invocations.length, 0);
  ctx.deactivate();
});

test("a property adapted twice in one context throws; other properties compose", () => {
  const agent = makeAgent([]);
  const ctx = new Context({ name: "Twice" });
  ctx.adapt(agent, Trait({ greet: function () { return "one"; } }));
  ctx.adapt(agent, Trait({ wave: function () { return "wave"; } }));
  assert.throws(
    () => ctx.adapt(agent, Trait({ greet: function () { return "two"; } })),
    /Property 'greet' already adapted for .* in Twice context/,
  );
  ctx.activate();
  assert.equal(agent.greet(), "one");
  assert.equal(agent.wave(), "wave");
  ctx.deactivate();
  // The same method in two contexts is composition, not a conflict.
  const other = new Context({ name: "Other" });
  other.adapt(agent, Trait({ greet: function () { return "other"; } }));
});

test("withdrawal leaves no method behind and never resets data", () => {
  const agent = makeAgent([]);
  const ctx = new Context({ name: "Option" });
  ctx.adapt(agent, Trait({ option: function () { this.speed += 10; } }));
  assert.equal(agent.option, undefined);
  ctx.activate();
  agent.option();
  agent.option();
  ctx.deactivate();
  assert.equal(agent.option, undefined);
  assert.equal(agent.speed, 20);
});

test("methods inherited from a class are the base that proceed reaches", () => {
  class Car {
    drive() { return "drive"; }
  }
  const car = new Car();
  const ctx = new Context({ name: "Careful" });
  ctx.adapt(car, Trait({ drive: function () { return `carefully ${this.proceed()}`; } }));
  ctx.activate();
  assert.equal(car.drive(), "carefully drive");
  ctx.deactivate();
  assert.equal(car.drive(), "drive");
  assert.equal(Object.prototype.hasOwnProperty.call(car, "drive"), false);
});

test("a method the program replaces on the object after adapt is its base from then on", () => {
  const log = [];
  const agent = {
    steerLeft() { log.push("old"); },
    option() { return "base"; },
  };
  const ctx = new Context({ name: "Overtake" });
  ctx.adapt(agent, Trait({ option: function () { this.steerLeft(); return `adapted ${this.proceed()}`; } }));
  agent.steerLeft = function () { log.push("new"); }; // the system re-binds an action
  ctx.activate();
  assert.equal(agent.option(), "adapted base");
  ctx.deactivate();
  agent.steerLeft();
  assert.deepEqual(log, ["new", "new"]);
  agent.option = function () { return "new base"; };
  ctx.activate();
  assert.equal(agent.option(), "adapted new base");
  ctx.deactivate();
  assert.equal(agent.option(), "new base");
});

test("adapt refuses values that are not objects and variations that are not traits", () => {
  const ctx = new Context({ name: "Strict" });
  assert.throws(() => ctx.adapt(42, Trait({})), /Values of type number cannot be adapted/);
  assert.throws(() => ctx.adapt({}, { option() {} }), TypeError);
  assert.throws(() => ctx.adapt(null, Trait({})), /Values of type null cannot be adapted/);
});

// Deploying defines properties on the object itself (proceed() at adapt, the variation's at
// activation, the object's own methods again): an object that cannot take them is refused at
// adapt with what to change, and nothing is recorded for it (no context holds on to it).
test("adapt refuses a frozen, sealed or non-extensible object, or a method it cannot redefine", () => {
  class Car {
    steerLeft() {}
  }
  const variation = Trait({ option: function () { return "adapted"; } });
  const cases = [
    ["frozen", Object.freeze(new Car()), "it is not extensible (frozen, sealed or Object.preventExtensions)"],
    ["sealed", Object.seal(new Car()), "it is not extensible (frozen, sealed or Object.preventExtensions)"],
    ["closed", Object.preventExtensions(new Car()), "it is not extensible (frozen, sealed or Object.preventExtensions)"],
    [
      "fixed method",
      Object.defineProperty(new Car(), "steerLeft", { value() {}, enumerable: true }),
      "its own property steerLeft is not configurable",
    ],
    [
      "fixed option",
      Object.defineProperty(new Car(), "option", { value() {}, enumerable: true }),
      "its own property option is not configurable",
    ],
  ];
  for (const [label, agent, problem] of cases) {
    const ctx = new Context({ name: "Context_60_0_1" });
    const before = Object.getOwnPropertyNames(agent);
    assert.throws(() => ctx.adapt(agent, variation), {
      name: "TypeError",
      message:
        `Context_60_0_1 context cannot adapt a Car: ${problem}; ` +
        "the runtime defines the variation's methods and proceed() on the object itself",
    }, label);
    assert.deepEqual(Object.getOwnPropertyNames(agent), before, label);
    assert.equal(cop.contexts.Default.adaptationFor(agent), undefined, label);
    assert.equal(ctx.adaptationFor(agent), undefined, label);
  }
});

// An object frozen after adapt cannot take its variations: activate() says so, and leaves the
// context inactive and every other object it adapts as it was, so that the program's finally
// (or none) has nothing to undo.
test("activating a context whose object was frozen after adapt fails whole, with what happened", () => {
  class Car {
    greet() { return "base"; }
  }
  const variation = Trait({ greet: function () { return "adapted"; } });
  const ctx = new Context({ name: "Context_60_0_1" });
  const other = new Car();
  const frozen = new Car();
  ctx.adapt(other, variation);
  ctx.adapt(frozen, variation);
  Object.freeze(frozen);
  assert.throws(() => ctx.activate(), {
    name: "TypeError",
    message:
      "Context_60_0_1 context cannot deploy its variations on a Car: it is not extensible " +
      "(frozen, sealed or Object.preventExtensions) since it was adapted",
  });
  assert.equal(ctx.isActive(), false);
  assert.equal(other.greet(), "base");
  assert.equal(frozen.greet(), "base");
  assert.throws(() => ctx.deactivate(), /Cannot deactivate inactive context/);
});

// proceed() is the runtime's on every adapted object: a proceed of the program's (own, or its
// class's) would be hidden by it for good, so such an object is refused; adapting an object a
// second time, or one that inherits from an adapted object, meets the runtime's own.
test("adapt refuses an object with a proceed of its own or of its class", () => {
  class Walker {
    proceed() { return "a step"; }
  }
  const variation = Trait({ option: function () { return "adapted"; } });
  for (const [agent, where] of [[new Walker(), " (inherited)"], [{ proceed() {} }, ""]]) {
    const ctx = new Context({ name: "Context_60_0_1" });
    assert.throws(() => ctx.adapt(agent, variation), {
      name: "TypeError",
      message:
        `Context_60_0_1 context cannot adapt ${where ? "a Walker" : "an object"}: it has a property proceed${where}, ` +
        "which the runtime's proceed() would hide: rename it; " +
        "the runtime defines the variation's methods and proceed() on the object itself",
    });
    assert.equal(cop.contexts.Default.adaptationFor(agent), undefined);
  }
  const agent = { greet() { return "base"; } };
  new Context("First").adapt(agent, variation);
  new Context("Second").adapt(agent, variation);
  const child = Object.create(agent);
  new Context("Third").adapt(child, variation);
});

// Two copies of the runtime (a generated folder that finds another context-traits than the
// program's own) would each keep the object's base behaviour and put its own proceed() on it:
// the second is refused, and told why, not to rename a method the program never wrote.
test("an object adapted by another copy of the runtime is refused with what to do", () => {
  const file = require.resolve("context-traits");
  const source = require("node:fs").readFileSync(file, "utf8");
  const other = { exports: {} };
  new Function("module", "exports", "require", source)(other, other.exports, require("node:module").createRequire(file));
  const agent = { greet() { return "base"; } };
  new other.exports.Context("Mine").adapt(agent, other.exports.Trait({ greet: function () { return "mine"; } }));
  assert.throws(() => new Context({ name: "Context_60_0_1" }).adapt(agent, Trait({ option: function () {} })), {
    name: "TypeError",
    message:
      "Context_60_0_1 context cannot adapt an object: it is adapted by another copy of context-traits " +
      "(two folders each with their own): have the program and the generated folders require one; " +
      "the runtime defines the variation's methods and proceed() on the object itself",
  });
});

test("an object without a prototype can be adapted, and errors about it name it", () => {
  const agent = Object.create(null);
  agent.greet = function () { return "base"; };
  const ctx = new Context({ name: "Bare" });
  ctx.adapt(agent, Trait({ greet: function () { return `adapted ${this.proceed()}`; } }));
  ctx.activate();
  assert.equal(agent.greet(), "adapted base");
  ctx.deactivate();
  assert.equal(agent.greet(), "base");
  assert.throws(() => ctx.adapt(agent, Trait({ greet: function () {} })), {
    message: "Property 'greet' already adapted for an object without a prototype in Bare context",
  });
  class Car {}
  const car = new Car();
  ctx.adapt(car, Trait({ greet: function () {} }));
  assert.throws(() => ctx.adapt(car, Trait({ greet: function () {} })), {
    message: "Property 'greet' already adapted for a Car in Bare context",
  });
});

test("contexts are named by { name } or a string, and the default context is active", () => {
  assert.equal(new Context({ name: "Context_60_0_1" }).name(), "Context_60_0_1");
  assert.equal(String(new Context("Plain")), "Plain context");
  assert.equal(new Context().name(), "anonymous");
  assert.equal(cop.contexts.Default.isActive(), true);
});

// A program that makes agents as it goes (one per episode, per vehicle) and drops them: the
// contexts hold what they adapt weakly, so a dropped agent is collected and no later activation
// pays for it (every agent ever adapted was kept, and updated by each activation of its context).
test("an adapted object the program drops is collected, and activations stop paying for it", () => {
  const script = `
    const { Context, Trait } = require("context-traits");
    const ctx = new Context({ name: "Context_60_0_1" });
    const variation = Trait({ option: function () { return "adapted"; } });
    const dropped = [];
    for (let i = 0; i < 200; i++) {
      const agent = { greet() { return "base"; } };
      ctx.adapt(agent, variation);
      dropped.push(new WeakRef(agent));
    }
    ctx.activate();
    ctx.deactivate();
    const kept = { greet() { return "base"; } };
    ctx.adapt(kept, variation);
    const alive = () => dropped.filter((ref) => ref.deref() !== undefined).length;
    (async () => {
      // a collection may leave an object or two for the next one (V8's background compiler,
      // on a loaded machine, can hold the last one for a while): collect, each time in a task
      // of its own (a WeakRef keeps its object for the rest of the task that made it or
      // dereferenced it), until none is left or two seconds have passed
      const deadline = Date.now() + 2000;
      do {
        await new Promise((resolve) => setTimeout(resolve, 5));
        global.gc();
      } while (alive() > 0 && Date.now() < deadline);
      ctx.activate();
      const option = kept.option();
      ctx.deactivate();
      console.log(alive(), option, kept.option);
    })();
  `;
  const ran = spawnSync(process.execPath, ["--expose-gc", "-e", script], { cwd: __dirname, encoding: "utf8" });
  assert.equal(ran.stderr, "");
  assert.equal(ran.stdout, "0 adapted undefined\n");
});

test("unadapt undoes one adapt: the object's own methods are back, its other traits stay", () => {
  const log = [];
  const agent = makeAgent(log);
  const ownGreet = agent.greet;
  const first = new Context({ name: "First" });
  const second = new Context({ name: "Second" });
  const option = Trait({ option: function () { return "option"; } });
  const greet = Trait({ greet: function (who) { return `first ${this.proceed(who)}`; } });
  const secondGreet = Trait({ greet: function (who) { return `second ${this.proceed(who)}`; } });
  first.adapt(agent, option);
  first.adapt(agent, greet);
  second.adapt(agent, secondGreet);
  first.activate();
  first.unadapt(agent, option); // while active: withdrawn at once, its other trait stays
  assert.equal(agent.option, undefined);
  assert.equal(agent.greet("ann"), "first hello ann");
  first.deactivate();
  first.unadapt(agent, greet);
  second.activate();
  assert.equal(agent.greet("bo"), "second hello bo");
  second.activate(); // (counted: unadapt while active twice over)
  assert.throws(() => first.unadapt(agent, greet), /First context does not adapt that object with that trait/);
  second.unadapt(agent, secondGreet);
  second.deactivate();
  second.deactivate();
  // No context adapts it: its own method, not a traced copy, and nothing the runtime added.
  assert.equal(agent.greet, ownGreet);
  assert.deepEqual(Object.keys(agent).sort(), ["greet", "speed"]);
  first.activate();
  assert.equal(agent.greet("cy"), "hello cy");
  first.deactivate();
  assert.deepEqual(log, ["base:ann", "base:bo", "base:cy"]);
});

test("an object every context has unadapted is no longer kept alive by the runtime", async () => {
  require("node:v8").setFlagsFromString("--expose-gc");
  const collect = require("node:vm").runInNewContext("gc");
  const ctx = new Context({ name: "Episode" });
  const option = Trait({ option: function () { return 1; } });
  // (made in a function of its own: a suspended async function can keep its last agent)
  const refs = (() => {
    const made = { released: [], kept: [] };
    for (const kind of ["released", "kept"]) {
      for (let i = 0; i < 3; i += 1) {
        const agent = makeAgent([]);
        ctx.adapt(agent, option);
        ctx.activate();
        agent.option();
        ctx.deactivate();
        if (kind === "released") {
          ctx.unadapt(agent, option);
        }
        made[kind].push(new WeakRef(agent));
      }
    }
    return made;
  })();
  const alive = (kind) => refs[kind].filter((ref) => ref.deref() !== undefined).length;
  // collections, each in a task of its own (a WeakRef keeps its object for the rest of the
  // task that made it; a collection may leave an object for the next one), until none is left
  // or two seconds have passed
  const deadline = Date.now() + 2000;
  do {
    await new Promise((resolve) => setTimeout(resolve, 5));
    collect();
  } while (alive("released") + alive("kept") > 0 && Date.now() < deadline);
  assert.equal(alive("released"), 0);
  assert.equal(alive("kept"), 0); // still adapted, but dropped by the program: contexts hold it weakly
});

test("adapt() leaves the prototypes of the object's own functions as they were", () => {
  // The base trait went through traits' Trait(), which freezes each function's prototype: a
  // class the object held could no longer take a property, and adapting a class's prototype
  // froze that prototype itself (through its constructor), then refused it as not extensible.
  class Sensor {
    read() {
      return 1;
    }
  }
  const agent = { Sensor, option() { return "none"; } };
  const context = new Context({ name: "Context_1" });
  context.adapt(agent, Trait({ option() { return "adapted"; } }));
  context.activate();
  assert.equal(agent.option(), "adapted");
  context.deactivate();
  assert.equal(Object.isFrozen(Sensor.prototype), false);
  const sensor = new Sensor();
  sensor.read = () => 2;
  assert.equal(sensor.read(), 2);

  class Robot {
    move() {
      return "base";
    }
  }
  const everyRobot = new Context({ name: "Context_2" });
  everyRobot.adapt(Robot.prototype, Trait({ move() { return "adapted"; } }));
  everyRobot.activate();
  assert.equal(new Robot().move(), "adapted");
  everyRobot.deactivate();
  assert.equal(new Robot().move(), "base");
  assert.equal(Object.isFrozen(Robot.prototype), false);
});
