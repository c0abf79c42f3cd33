"""Word lists from general English knowledge: which lemmas can evoke which task, and what
kinds of things nouns name.

The CRFs see these as features (``lex:verb=bringing``, ``lex:object``, ...), so
a word the corpus never shows ("snatch the remote", "the credenza") still
looks like its class. The lists are written from the language, not from the
corpus; a word may sit in several lists ("take" brings or takes, "turn" moves
or switches) and the CRF settles it from context.
"""

from __future__ import annotations

from functools import lru_cache

# The condition words live with the graph rules, which read them too (one definition);
# the words of a relative motion with the contract that says what they amount to.
from decomplex_bt.contract.motion import DIRECTION_WORDS, MEASURE_WORDS
from decomplex_bt.graph import BRANCH_WORDS, CONDITION_MARKS

TASK_VERBS: dict[str, frozenset[str]] = {
    "motion": frozenset(
        "go move come head walk drive navigate proceed return run step travel enter approach "
        "follow turn back wander roll rush hurry advance reach visit exit leave drive steer "
        "continue stroll pop nip dash race cross climb descend ascend meet join "
        "spin rotate pivot swivel twirl scoot shift sidestep slide budge inch reverse retreat face "
        "swing stride march jog amble mosey trundle scurry zip whizz zoom wheel nip venture stop "
        "hop shuffle toddle edge nudge creep scuttle scooch scootch saunter traipse sneak tiptoe shimmy "
        "potter pootle mooch hobble waddle scamper dart park".split()
    ),
    "bringing": frozenset(
        "bring fetch get give hand deliver carry pass transport take serve return retrieve "
        "supply send ferry lug haul offer provide convey drag tow wheel shuttle bear lend "
        "cart chuck toss shift schlep".split()
    ),
    "taking": frozenset(
        "take pick grab collect lift grasp seize remove get retrieve snatch hold gather "
        "obtain pull fish scoop clear empty withdraw extract nab pluck yank tug drag wheel unhook unpack "
        "snag swipe nick pinch unclip".split()
    ),
    "placing": frozenset(
        "put place leave drop set release lay store stack deposit position rest hang stow "
        "keep throw toss insert dump return park pour load unload move arrange tuck "
        "chuck plonk plop shove stick pop prop lean perch slot slip hang stash file shelve "
        "stand lie pile heap bung drape hide sling dangle nestle wedge".split()
    ),
    "searching": frozenset(
        "find search look locate seek check spot hunt explore scan discover track "
        "scout rummage browse detect identify trace "
        "dig poke comb root scrounge ferret forage sniff scour".split()
    ),
    "check_state": frozenset(
        "be check see verify confirm ensure examine inspect test determine know seem "
        "look appear remain stay feel smell sound taste tell".split()
    ),
    "switching": frozenset(
        "turn switch power start stop activate deactivate shut kill boot enable disable run "
        "dim plug unplug mute light extinguish flip toggle cut crank reboot restart fire click pop "
        "whack flick knock hit bang stick throw slap".split()
    ),
    "opening": frozenset("open unlock unseal uncover unzip unlatch unbolt unwrap unscrew crack raise prop throw fling pull roll pop wind".split()),
    "closing": frozenset("close shut lock seal cover zip slam latch bolt fasten push snap draw pull slide lower shove wind".split()),
}
"""Lemmas that can evoke each task type (docs/interpretation.md)."""

OBJECT_NOUNS: frozenset[str] = frozenset(
    "pen pencil mug cup glass bottle book notebook phone remote key keys wallet bag box "
    "plate bowl spoon fork knife towel pillow blanket apple banana orange fruit coffee tea "
    "water milk juice beer wine soda can jar sandwich bread cookie snack medicine pill pills "
    "glasses spectacles umbrella hat coat jacket shoe shoes sock socks shirt toy ball doll "
    "laptop tablet charger cable battery batteries newspaper magazine letter paper envelope "
    "package parcel scissors tape hammer screwdriver tool tools brush comb toothbrush soap "
    "shampoo sponge dish dishes pan pot kettle teapot tray basket bin trash rubbish garbage "
    "vase flower flowers plant candle card cards game controller headphones earphones watch "
    "ring jewellery jewelry purse backpack suitcase folder file document receipt bill mail "
    "chocolate cake pizza salad soup egg eggs cheese butter sugar salt pepper ketchup sauce "
    "cereal yogurt thing things item object stuff one ones lid cloth napkin tissue tissues "
    "sponge detergent bucket mop broom duster vacuum cushion mat rug picture photo frame "
    "clock torch flashlight lighter matches marker crayon eraser ruler stapler calculator "
    "thermometer inhaler vitamins cane walker slippers gloves scarf belt tie dress trousers "
    "pants bottle flask thermos lunchbox container tupperware".split()
)
"""Nouns of things a robot can carry."""

PLACE_NOUNS: frozenset[str] = frozenset(
    "kitchen bedroom bathroom livingroom room hall hallway corridor garage garden yard "
    "balcony terrace porch office study basement cellar attic pantry closet wardrobe "
    "table desk shelf shelves bookshelf bookcase counter countertop cupboard cabinet drawer "
    "sink fridge refrigerator freezer oven microwave dishwasher bed sofa couch chair armchair "
    "stool bench floor ground corner wall window door doorway entrance exit stairs staircase "
    "upstairs downstairs nightstand dresser sideboard cart trolley box bin basket tray rack "
    "hook island stove hob cooker bathtub tub shower toilet laundry washer dryer lobby "
    "reception dining lounge nursery playroom library workshop shed patio deck house home "
    "apartment flat building place spot area side top bottom inside outside front back "
    "left right middle center centre there here".split()
)
"""Rooms, furniture and containers: where things are or go."""

APPLIANCE_NOUNS: frozenset[str] = frozenset(
    "tv television lamp light lights fan heater radiator radio stereo speaker computer "
    "laptop monitor screen printer oven stove microwave kettle toaster dishwasher washer "
    "dryer fridge refrigerator freezer iron vacuum cleaner conditioner ac aircon air "
    "coffeemaker machine blender mixer projector console router alarm music tap faucet "
    "shower heating cooker hob grill boiler hairdryer charger camera thermostat".split()
)
"""Things with an operational state (on / off)."""

OPENABLE_NOUNS: frozenset[str] = frozenset(
    "door window drawer cupboard cabinet fridge refrigerator freezer oven microwave box lid "
    "jar bottle curtain curtains blinds shutter shutters gate wardrobe closet dishwasher "
    "washer safe suitcase bag envelope package parcel tap can container".split()
)
"""Things that open and close."""

PERSON_WORDS: frozenset[str] = frozenset(
    "me i you him her us them myself someone somebody everyone person people man woman "
    "boy girl child children kid kids baby guest guests visitor mom mum mother dad father "
    "grandma grandpa grandmother grandfather granny brother sister son daughter wife "
    "husband friend neighbour neighbor boss doctor nurse owner user master sir madam "
    "anna john mary peter paul tom sarah emma james david lisa mike alice bob maria".split()
)
"""People (and a few common first names: the parser sees names as PROPN too)."""

STATE_WORDS: frozenset[str] = frozenset(
    "on off open closed shut hot cold warm cool empty full clean dirty wet dry ready running "
    "locked unlocked broken working available lit dark bright charged plugged unplugged "
    "done cooked raw fresh boiling frozen melted spoiled tidy messy full half loud quiet "
    "there here present missing free occupied busy asleep awake up down "
    # lemmas of participles that name a state ("is charged", "is finished"): features look words up by lemma
    "charge finish preheat wrap slice fold wash fill load unload plug unplug lock unlock melt freeze spoil "
    "break idle".split()
)
"""Words that name a state to test or set."""

NEGATIONS: frozenset[str] = frozenset("not n't no never nothing nowhere none cannot neither nor unable fail".split())

ALTERNATIVES: frozenset[str] = BRANCH_WORDS | {"instead", "failing"}

HEDGES: frozenset[str] = frozenset(
    "might may could maybe perhaps probably possibly think guess suppose believe reckon "
    "suspect likely chance wonder".split()
)
"""Words that make a statement a guess to be checked ("the iron might still be on")."""

SEQUENCE_WORDS: frozenset[str] = frozenset("then after afterwards next finally later first before also".split())

BRANCH_END_PHRASES: tuple[tuple[str, ...], ...] = (
    ("either", "way"), ("in", "any", "case"), ("whatever", "happens"), ("regardless",), ("no", "matter", "what"),
    ("in", "both", "cases"), ("anyway",), ("anyhow",), ("in", "either", "case"), ("whichever", "way"),
)
"""Phrases that close every open branch: the tasks after them are sequential again (docs/annotation.md)."""

FAILURE_WORDS: frozenset[str] = frozenset("fail fails failed work works working possible manage budge".split())
"""Words of a bare failure clause after a command ("if that fails", "if it doesn't work", "if that's not possible")."""

ATTEMPT_PHRASES: tuple[tuple[str, ...], ...] = (
    ("try",), ("attempt",), ("have", "a", "go", "at"), ("have", "a", "crack", "at"), ("have", "a", "shot", "at"),
    ("have", "a", "bash", "at"), ("have", "a", "stab", "at"), ("take", "a", "stab", "at"), ("take", "a", "shot", "at"),
    ("make", "an", "attempt"), ("do", "your", "best"), ("see", "if", "you", "can"),
)
"""Phrases that make a command's outcome uncertain ("try to open the window", "have a go at opening it"): it may be a condition."""

ATTEMPT_WORDS: frozenset[str] = frozenset(p[0] for p in ATTEMPT_PHRASES if len(p) == 1)
"""The one-word attempt phrases: a verb whose head is one of them is attempted ("try and open it")."""

REPLACEMENT_WORDS: frozenset[str] = frozenset("instead just rather".split())
"""Words that mark a task as the replacement of an earlier one ("... just bring me the socks", "... instead")."""

REQUEST_WORDS: frozenset[str] = frozenset(
    "please you u ya i can could would will 'll 'd want need like just also kindly go come be sure to".split()
)
"""Words of a request that stand between a connective and its verb ("and then could you please close ...")."""


@lru_cache(maxsize=8192)
def verb_classes(lemma: str) -> tuple[str, ...]:
    """The task types ``lemma`` can evoke by :data:`TASK_VERBS` (cached: lemmas repeat)."""
    w = lemma.lower()
    return tuple(t for t, verbs in TASK_VERBS.items() if w in verbs)


@lru_cache(maxsize=8192)
def lexicon_features(lemma: str) -> tuple[str, ...]:
    """The lexicon classes of ``lemma`` as CRF attribute names (cached: lemmas repeat)."""
    w = lemma.lower()
    out = [f"lex:verb={t}" for t in verb_classes(w)]
    for name, words in (
        ("object", OBJECT_NOUNS),
        ("place", PLACE_NOUNS),
        ("appliance", APPLIANCE_NOUNS),
        ("openable", OPENABLE_NOUNS),
        ("person", PERSON_WORDS),
        ("state", STATE_WORDS),
        ("mark", CONDITION_MARKS),
        ("neg", NEGATIONS),
        ("alt", ALTERNATIVES),
        ("hedge", HEDGES),
        ("seq", SEQUENCE_WORDS),
        ("direction", DIRECTION_WORDS),
        ("measure", MEASURE_WORDS),
    ):
        if w in words:
            out.append(f"lex:{name}")
    return tuple(out)
