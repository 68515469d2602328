"use strict";
/*
 * Context Traits for Node (CommonJS): the part of the Context Traits API
 * (https://github.com/tagae/context-traits) that autocop's generated adaptations use, written
 * anew on the same foundations: npm's traits@0.4.0 for traits, underscore for collections.
 *
 *   const cop = require("context-traits");
 *   const ctx = new cop.Context({ name: "Context_60_0_1" }); // or new cop.Context("...")
 *   ctx.adapt(agent, cop.Trait({ option: function () { this.steerLeft(); } }));
 *   ctx.activate(); agent.option(); ctx.deactivate();
 *
 * Semantics, as in the original:
 * - activation counting: activate() and deactivate() nest, behaviour changes only on 0 -> 1 and
 *   1 -> 0, and deactivating an inactive context throws;
 * - youngest activation first: when active contexts adapt the same property of an object, the
 *   most recently activated one is deployed (the activation-age policy of the context manager);
 * - this.proceed() inside an adapted method calls the next older variation, and finally the
 *   object's own method; with no arguments it passes on the arguments of the current call;
 * - adapting a property twice in one context throws at adapt().
 * Deliberate differences: withdrawing an adaptation removes what it deployed (the original only
 * redeploys the youngest remaining trait, which can leave a withdrawn method in place or reset
 * data properties); a method the program puts on an adapted object in place of its own is its
 * base from then on (the original puts the one recorded at adapt() back at the next
 * activation); proceed() reaches a base method inherited from a prototype; adapt() refuses,
 * before it changes anything, an object that cannot take the properties deploying defines (not
 * extensible, or an own method that is not configurable), that has a proceed of its own or
 * its class's (which proceed() would hide) or that another copy of this runtime adapted, and
 * takes one without a prototype, and leaves the prototypes of the object's own functions as
 * they were (a class it holds, a class's constructor; traits freezes them); an activate()
 * that cannot deploy (an object frozen after adapt) is undone whole before it throws; a
 * context holds the objects it adapts weakly, so that one the program drops is collected;
 * namespaces and the browser loader of context modules are not provided.
 */

const _ = require("underscore");
const { Trait } = require("traits");

// ---- policies ----------------------------------------------------------------------------

class Policy {
  // The adaptations of one object, most preferred first (a new array).
  order(adaptations) {
    return adaptations.slice().sort((first, second) => {
      if (first.object !== second.object) {
        throw new Error("Refusing to order adaptations of different objects");
      }
      return this.compare(first, second);
    });
  }

  compare() {
    throw new Error("There is no criterium to order adaptations");
  }

  name() {
    return "anonymous";
  }

  toString() {
    return `${this.name()} policy`;
  }
}

class ActivationAgePolicy extends Policy {
  compare(first, second) {
    return first.context.activationAge() - second.context.activationAge();
  }

  name() {
    return "activation age";
  }
}

// ---- adaptations and the manager that deploys them ---------------------------------------

class Adaptation {
  constructor(context, object, trait) {
    this.context = context;
    this.object = object;
    this.trait = trait; // property name -> descriptor (methods traced, proceed included)
    this.parts = []; // {trait, traced} of each adapt(object, trait), composed into `trait`
    this.reference = null; // a WeakRef of object: how its context holds it
  }

  toString() {
    return `Adaptation for ${described(this.object)} in ${this.context}`;
  }
}

class Manager {
  constructor() {
    this.active = new WeakMap(); // object -> its deployed adaptations, in deployment order
    this.chains = new WeakMap(); // object -> cache: ordered chain and methods by name
    this.deployed = new WeakMap(); // object -> Map: property this runtime deployed -> its value
    this.invocations = []; // [name, args, method] of every traced method still running
    this.policy = new ActivationAgePolicy();
    this.totalActivations = 0;
  }

  deployAdaptation(adaptation) {
    if (!Object.isExtensible(adaptation.object)) {
      // adapt() refused such an object: it was frozen (sealed, closed) after that
      throw new TypeError(
        `${adaptation.context} cannot deploy its variations on ${described(adaptation.object)}: ` +
          "it is not extensible (frozen, sealed or Object.preventExtensions) since it was adapted",
      );
    }
    const list = this.active.get(adaptation.object) || [];
    list.push(adaptation);
    this.active.set(adaptation.object, list);
    this.updateBehaviorOf(adaptation.object);
  }

  withdrawAdaptation(adaptation) {
    const list = this.active.get(adaptation.object) || [];
    const index = list.indexOf(adaptation);
    if (index === -1) {
      throw new Error("Attempt to withdraw unmanaged adaptation");
    }
    list.splice(index, 1);
    this.updateBehaviorOf(adaptation.object);
  }

  adaptationChainFor(object) {
    let cache = this.chains.get(object);
    if (cache === undefined) {
      const relevant = this.active.get(object) || [];
      if (relevant.length === 0) {
        throw new Error(`No adaptations found for ${described(object)}`);
      }
      cache = { chain: this.policy.order(relevant), methods: new Map() };
      this.chains.set(object, cache);
    }
    return cache.chain;
  }

  // Deploy, per property, the variation of the most preferred adaptation that has it; remove
  // what a withdrawn adaptation had deployed and no remaining one provides.
  updateBehaviorOf(object) {
    this.chains.delete(object);
    adoptReplacedMethods(object, this.deployed.get(object));
    const winners = new Map();
    for (const adaptation of this.adaptationChainFor(object)) {
      for (const name of Object.getOwnPropertyNames(adaptation.trait)) {
        const descriptor = adaptation.trait[name];
        if (!winners.has(name) && !descriptor.required) {
          winners.set(name, descriptor);
        }
      }
    }
    for (const name of (this.deployed.get(object) || new Map()).keys()) {
      if (!winners.has(name)) {
        delete object[name];
      }
    }
    const deployed = new Map();
    winners.forEach((descriptor, name) => {
      Object.defineProperty(object, name, deployable(descriptor));
      deployed.set(name, descriptor.value);
    });
    this.deployed.set(object, deployed);
    return this;
  }

  // The methods called by successive proceed()s for `name` on `object`, youngest first.
  orderedMethods(object, name) {
    this.adaptationChainFor(object);
    const cache = this.chains.get(object);
    let methods = cache.methods.get(name);
    if (methods === undefined) {
      methods = cache.chain
        .map((adaptation) => adaptation.trait[name])
        .filter((descriptor) => descriptor !== undefined && _.isFunction(descriptor.value))
        .map((descriptor) => descriptor.value);
      const inherited = inheritedMethod(object, name);
      if (inherited !== undefined) {
        methods.push(inherited);
      }
      cache.methods.set(name, methods);
    }
    return methods;
  }
}

// A method the program put on the object in place of one this runtime deployed (an action
// re-bound after adapt) is the object's own method from then on: the default context's record
// of its base behaviour takes it, so that no later activation puts the earlier one back.
function adoptReplacedMethods(object, deployed) {
  const replaced = {};
  (deployed || new Map()).forEach((value, name) => {
    const own = Object.getOwnPropertyDescriptor(object, name);
    if (own !== undefined && own.value !== value && _.isFunction(own.value)) {
      replaced[name] = own.value;
    }
  });
  if (!_.isEmpty(replaced)) {
    const base = contexts.Default.adaptationFor(object);
    base.trait = Trait.override(traceableTrait(Trait(replaced)), base.trait);
  }
}

function deployable(descriptor) {
  if ("get" in descriptor || "set" in descriptor) {
    return { get: descriptor.get, set: descriptor.set, enumerable: true, configurable: true };
  }
  return { value: descriptor.value, writable: true, enumerable: true, configurable: true };
}

// ---- traced methods and proceed ----------------------------------------------------------

const inheritedWrappers = new WeakMap(); // prototype method -> its traced wrapper
const tracedMethods = new WeakMap(); // traced wrapper -> the method it calls

function traceableMethod(name, method) {
  const wrapper = function () {
    const invocations = manager.invocations;
    invocations.push([name, arguments, wrapper]);
    try {
      return method.apply(this, arguments);
    } finally {
      invocations.pop();
    }
  };
  tracedMethods.set(wrapper, method);
  return wrapper;
}

function traceableTrait(trait) {
  const traced = {};
  for (const name of Object.getOwnPropertyNames(trait)) {
    const descriptor = trait[name];
    traced[name] = _.isFunction(descriptor.value)
      ? _.extend({}, descriptor, { value: traceableMethod(name, descriptor.value) })
      : descriptor;
  }
  return Object.freeze(traced);
}

// A method the object inherits and has no own version of: the end of a proceed chain.
function inheritedMethod(object, name) {
  const base = contexts.Default.adaptationFor(object);
  if (base !== undefined && base.trait[name] !== undefined) {
    return undefined;
  }
  const prototype = Object.getPrototypeOf(object);
  const method = prototype === null ? undefined : prototype[name];
  if (!_.isFunction(method)) {
    return undefined;
  }
  let wrapper = inheritedWrappers.get(method);
  if (wrapper === undefined) {
    wrapper = traceableMethod(name, method);
    inheritedWrappers.set(method, wrapper);
  }
  return wrapper;
}

// Marks the proceed() of every copy of this runtime (a registered symbol is the same in each),
// so that one copy tells an object another copy adapted from one with a proceed of its own.
const RUNTIME_PROCEED = Symbol.for("context-traits: proceed");

const Extensible = Trait({
  proceed: function () {
    const invocations = manager.invocations;
    if (invocations.length === 0) {
      throw new Error("Proceed must be called from an adaptation");
    }
    const [name, args, method] = invocations[invocations.length - 1];
    const alternatives = manager.orderedMethods(this, name);
    const index = alternatives.indexOf(method);
    if (index === -1) {
      throw new Error("Cannot proceed from an inactive adaptation");
    }
    if (index + 1 === alternatives.length) {
      throw new Error("Cannot proceed further");
    }
    return alternatives[index + 1].apply(this, arguments.length === 0 ? args : arguments);
  },
});
Object.defineProperty(Extensible.proceed.value, RUNTIME_PROCEED, { value: true });

// ---- composition strategies --------------------------------------------------------------

function withoutConflicts(trait, adaptation) {
  for (const name of Object.getOwnPropertyNames(trait)) {
    if (trait[name].conflict) {
      throw new Error(`Property '${name}' already adapted for ${described(adaptation.object)} in ${adaptation.context}`);
    }
  }
  return trait;
}

const strategies = {
  // A context adapting an object again: a property adapted twice is an error.
  compose: (adaptation, trait) => withoutConflicts(Trait.compose(adaptation.trait, trait), adaptation),
  // The default context recording an object's own methods: what it already has stays.
  preserve: (adaptation, trait) => Trait.override(adaptation.trait, trait),
};

// When the last context adapting `object` unadapts it: its own methods go back in place of
// the traced ones the default context deployed, what the runtime added (proceed) goes, and the
// default context forgets it.
function releaseObject(object) {
  const base = contexts.Default.adaptationFor(object);
  (manager.deployed.get(object) || new Map()).forEach((value, name) => {
    const own = Object.getOwnPropertyDescriptor(object, name);
    if (own === undefined || own.value !== value) {
      return; // the program put its own value there: it stays
    }
    const descriptor = base.trait[name];
    if (descriptor !== undefined && name !== "proceed" && tracedMethods.has(descriptor.value)) {
      object[name] = tracedMethods.get(descriptor.value);
    } else {
      delete object[name];
    }
  });
  contexts.Default.forget(base);
  manager.active.delete(object);
  manager.chains.delete(object);
  manager.deployed.delete(object);
}

// The object's own methods, except what this runtime deployed: its base behaviour.
// The object's own methods as a trait. Not through Trait(): traits freezes the prototype of
// each function it is given, and these are the program's own (a class the object holds, or,
// adapting a class's prototype, its constructor, whose prototype is that object itself).
function baseTrait(object) {
  const deployed = manager.deployed.get(object) || new Map();
  const trait = {};
  for (const name of Object.getOwnPropertyNames(object)) {
    const descriptor = Object.getOwnPropertyDescriptor(object, name);
    if (!deployed.has(name) && _.isFunction(descriptor.value)) {
      trait[name] = {
        value: descriptor.value,
        writable: true,
        enumerable: true,
        configurable: true,
        method: true,
      };
    }
  }
  return trait;
}

function isTrait(value) {
  return (
    _.isObject(value) &&
    Object.getOwnPropertyNames(value).every((name) => {
      const descriptor = value[name];
      return _.isObject(descriptor) && ("value" in descriptor || "get" in descriptor || "set" in descriptor);
    })
  );
}

// An object or a function: what can be adapted (one without a prototype too, which is not an
// instanceof Object).
function isObject(value) {
  return (typeof value === "object" && value !== null) || typeof value === "function";
}

// Why deploying on object would fail half-way (Object.defineProperty's TypeError after some
// properties were defined), or undefined: deploying defines proceed() at adapt, the trait's
// properties at activation, and the object's own methods again, traced.
function adaptationProblem(object, trait) {
  if (!Object.isExtensible(object)) {
    return "it is not extensible (frozen, sealed or Object.preventExtensions)";
  }
  const owner = ownerOf(object, "proceed");
  if (owner !== null && !(manager.deployed.get(owner) || new Map()).has("proceed")) {
    const proceed = Object.getOwnPropertyDescriptor(owner, "proceed").value;
    if (_.isFunction(proceed) && proceed[RUNTIME_PROCEED] === true) {
      return (
        "it is adapted by another copy of context-traits (two folders each with their own): " +
        "have the program and the generated folders require one"
      );
    }
    const where = owner === object ? "" : " (inherited)";
    return `it has a property proceed${where}, which the runtime's proceed() would hide: rename it`;
  }
  const redefined = Object.getOwnPropertyNames(object).filter((name) =>
    _.isFunction(Object.getOwnPropertyDescriptor(object, name).value),
  );
  for (const name of _.union(redefined, Object.getOwnPropertyNames(trait), ["proceed"])) {
    const own = Object.getOwnPropertyDescriptor(object, name);
    if (own !== undefined && !own.configurable) {
      return `its own property ${name} is not configurable`;
    }
  }
  return undefined;
}

// The object on object's prototype chain that holds the property name itself, or null.
function ownerOf(object, name) {
  let holder = object;
  while (holder !== null && !Object.prototype.hasOwnProperty.call(holder, name)) {
    holder = Object.getPrototypeOf(holder);
  }
  return holder;
}

// An object, in an error message: its own text if it has one, else what class it is an instance
// of (an object without a prototype has no toString at all).
function described(object) {
  const prototype = Object.getPrototypeOf(object);
  if (prototype === null) {
    return "an object without a prototype";
  }
  if (typeof object === "function") {
    return `function ${object.name || "(anonymous)"}`;
  }
  if (object.toString !== Object.prototype.toString) {
    return String(object);
  }
  const name = prototype.constructor && prototype.constructor.name;
  if (!name || name === "Object") {
    return "an object";
  }
  return `${/^[AEIOU]/i.test(name) ? "an" : "a"} ${name}`;
}

// ---- contexts ----------------------------------------------------------------------------

class Context {
  // `new Context({ name: "..." })` (the form the generated code uses) or `new Context("...")`.
  constructor(spec) {
    this.activationCount = 0;
    // What the context adapts, held weakly: an object the program drops is collected, and no
    // later activation deploys on it. A WeakRef per object, to deploy on at activation (the
    // dead ones swept as they are met, and whenever the set has doubled since the last sweep),
    // and the adaptation of each, by object.
    this.adaptedObjects = new Set();
    this.adaptationOf = new WeakMap();
    this.sizeAtSweep = 0;
    this.manager = manager;
    const name = _.isString(spec) ? spec : spec != null ? spec.name : undefined;
    this.contextName = name == null ? "anonymous" : String(name);
  }

  name() {
    return this.contextName;
  }

  toString() {
    return `${this.name()} context`;
  }

  activate() {
    if (++this.activationCount === 1) {
      this.activationStamp = ++this.manager.totalActivations;
      const deployed = [];
      try {
        for (const reference of this.adaptedObjects) {
          const object = reference.deref();
          if (object === undefined) {
            this.adaptedObjects.delete(reference); // collected: nothing to deploy on
            continue;
          }
          const adaptation = this.adaptationOf.get(object);
          this.manager.deployAdaptation(adaptation);
          deployed.push(adaptation);
        }
      } catch (error) {
        // all or nothing: the context stays inactive and no object keeps a variation of it
        deployed.reverse().forEach((adaptation) => this.manager.withdrawAdaptation(adaptation));
        this.activationCount = 0;
        delete this.activationStamp;
        throw error;
      }
    }
    return this;
  }

  deactivate() {
    if (this.activationCount === 0) {
      throw new Error(
        `Cannot deactivate inactive context ${this.name()}: every deactivate() must pair with an earlier activate()`,
      );
    }
    if (--this.activationCount === 0) {
      for (const reference of this.adaptedObjects) {
        const object = reference.deref();
        if (object !== undefined) {
          this.manager.withdrawAdaptation(this.adaptationOf.get(object));
        }
      }
      delete this.activationStamp;
    }
    return this;
  }

  isActive() {
    return this.activationCount > 0;
  }

  // How many activations of any context happened since this one's (0: the youngest).
  activationAge() {
    return this.manager.totalActivations - this.activationStamp;
  }

  adapt(object, trait) {
    if (!isObject(object)) {
      throw new Error(`Values of type ${object === null ? "null" : typeof object} cannot be adapted.`);
    }
    if (!isTrait(trait)) {
      throw new TypeError(`${this}: adapt(object, trait) expects a trait made with Trait({...})`);
    }
    const problem = adaptationProblem(object, trait);
    if (problem !== undefined) {
      throw new TypeError(
        `${this} cannot adapt ${described(object)}: ${problem}; ` +
          "the runtime defines the variation's methods and proceed() on the object itself",
      );
    }
    const first = this.adaptationFor(object) === undefined;
    contexts.Default.addAdaptation(object, baseTrait(object), strategies.preserve);
    this.addAdaptation(object, trait, strategies.compose);
    if (first) {
      adaptingContexts.set(object, (adaptingContexts.get(object) || 0) + 1);
    }
    return this;
  }

  addAdaptation(object, trait, strategy) {
    const traced = traceableTrait(trait);
    let adaptation = this.adaptationFor(object);
    if (adaptation) {
      adaptation.trait = strategy(adaptation, traced);
      adaptation.parts.push({ trait, traced });
      if (this.isActive()) {
        this.manager.updateBehaviorOf(object);
      }
    } else {
      adaptation = new Adaptation(this, object, null);
      adaptation.trait = withoutConflicts(Trait.compose(traced, Extensible), adaptation);
      adaptation.parts.push({ trait, traced });
      adaptation.reference = new WeakRef(object);
      this.adaptationOf.set(object, adaptation);
      this.adaptedObjects.add(adaptation.reference);
      if (this.adaptedObjects.size > Math.max(64, 2 * this.sizeAtSweep)) {
        for (const reference of this.adaptedObjects) {
          if (reference.deref() === undefined) {
            this.adaptedObjects.delete(reference);
          }
        }
        this.sizeAtSweep = this.adaptedObjects.size;
      }
      if (this.isActive()) {
        this.manager.deployAdaptation(adaptation);
      }
    }
    return this;
  }

  // Undo adapt(object, trait): the trait's variations leave the object (at once if this
  // context is active), and once no context adapts the object any more it has its own methods
  // back and the runtime keeps no reference to it.
  unadapt(object, trait) {
    const adaptation = this.adaptationFor(object);
    const at = adaptation === undefined ? -1 : adaptation.parts.findIndex((part) => part.trait === trait);
    if (at === -1) {
      throw new Error(`${this} does not adapt that object with that trait (unadapt undoes one adapt(object, trait))`);
    }
    adaptation.parts.splice(at, 1);
    if (adaptation.parts.length > 0) {
      const traced = adaptation.parts.map((part) => part.traced);
      adaptation.trait = withoutConflicts(Trait.compose(...traced, Extensible), adaptation);
      if (this.isActive()) {
        this.manager.updateBehaviorOf(object);
      }
      return this;
    }
    this.forget(adaptation);
    if (this.isActive()) {
      this.manager.withdrawAdaptation(adaptation);
    }
    const adapting = adaptingContexts.get(object) - 1;
    if (adapting > 0) {
      adaptingContexts.set(object, adapting);
    } else {
      adaptingContexts.delete(object);
      releaseObject(object);
    }
    return this;
  }

  adaptationFor(object) {
    return this.adaptationOf.get(object);
  }

  // The context holds nothing of the adaptation's object any more.
  forget(adaptation) {
    this.adaptedObjects.delete(adaptation.reference);
    this.adaptationOf.delete(adaptation.object);
  }
}

// One manager coordinates all contexts; the default context holds the base behaviour of every
// adapted object and is always active.
const manager = new Manager();
const adaptingContexts = new WeakMap(); // object -> how many contexts besides the default adapt it
const contexts = { Default: new Context("default") };
contexts.Default.activate();

module.exports = { Context, Policy, ActivationAgePolicy, Trait, contexts };
