"""The words the corpus generator composes from: things, places, people, verbs and phrasings.

The apartment world's vocabulary (worlds/apartment.yaml) is here together with
many more household items, rooms and appliances, so that the language models
see names they will meet in other homes too. Each entry carries just enough
grammar (plural, mass noun, preposition, states) to build natural phrases.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Thing:
    """Something a phrase can name: an object, a place or an appliance.

    ``plural``/``mass`` choose determiners and pronouns; ``prep`` is the
    preposition of a place ("on" a surface, "in" a container or room);
    ``states`` are the state words a check_state condition may test.
    """

    noun: str
    plural: bool = False
    mass: bool = False
    adjectives: tuple[str, ...] = ()
    prep: str = "in"
    states: tuple[str, ...] = ()
    openable: bool = False

    @property
    def copula(self) -> str:
        return "are" if self.plural else "is"

    @property
    def pronoun(self) -> str:
        return "them" if self.plural else "it"


_COLOURS = ("red", "blue", "green", "black", "white", "yellow", "grey")

OBJECTS: tuple[Thing, ...] = (
    Thing("mug", adjectives=_COLOURS + ("empty", "clean", "dirty"), states=("empty", "full", "clean", "dirty")),
    Thing("cup", adjectives=_COLOURS + ("empty", "clean"), states=("empty", "full", "clean", "dirty")),
    Thing("pen", adjectives=("red", "blue", "black", "green")),
    Thing("notebook", adjectives=("blue", "red", "small", "new", "old")),
    Thing("book", adjectives=("red", "old", "new", "big", "thick")),
    Thing("remote", adjectives=("tv", "black", "small")),
    Thing("remote control", adjectives=("black", "grey")),
    Thing("phone", adjectives=("black", "old", "new"), states=("charged",)),
    Thing("keys", plural=True, adjectives=("car", "house", "spare")),
    Thing("milk", mass=True, adjectives=("cold", "fresh"), states=("cold", "fresh")),
    Thing("juice", mass=True, adjectives=("orange", "apple", "cold"), states=("cold",)),
    Thing("water bottle", adjectives=("blue", "green", "empty", "full"), states=("empty", "full")),
    Thing("bottle", adjectives=("empty", "green", "plastic"), states=("empty", "full")),
    Thing("apple", adjectives=("red", "green", "big")),
    Thing("coffee", mass=True, adjectives=("hot", "black", "fresh"), states=("hot", "cold", "ready")),
    Thing("tea", mass=True, adjectives=("hot", "green", "black"), states=("hot", "cold", "ready")),
    Thing("glasses", plural=True, adjectives=("reading", "black")),
    Thing("spectacles", plural=True, adjectives=("reading",)),
    Thing("towel", adjectives=("white", "blue", "clean", "big", "dry"), states=("dry", "wet", "clean")),
    Thing("medicine", mass=True, adjectives=("cough",)),
    Thing("pills", plural=True, adjectives=("white", "blue")),
    Thing("laptop", adjectives=("black", "grey", "old", "new"), states=("charged",)),
    Thing("charger", adjectives=("phone", "laptop", "white")),
    Thing("umbrella", adjectives=("black", "red", "big")),
    Thing("wallet", adjectives=("brown", "black", "leather")),
    Thing("newspaper", adjectives=("morning",)),
    Thing("magazine", adjectives=("new",)),
    Thing("spoon", adjectives=("big", "small", "clean")),
    Thing("plate", adjectives=("white", "big", "clean", "dirty"), states=("clean", "dirty", "empty")),
    Thing("bowl", adjectives=("blue", "big", "empty"), states=("empty", "full")),
    Thing("blanket", adjectives=("warm", "blue", "wool")),
    Thing("pillow", adjectives=("white", "soft")),
    Thing("socks", plural=True, adjectives=("clean", "warm", "black")),
    Thing("slippers", plural=True, adjectives=("warm", "blue")),
    Thing("scissors", plural=True, adjectives=("sharp", "small")),
    Thing("scarf", adjectives=("red", "wool")),
    Thing("toothbrush", adjectives=("blue", "new")),
    Thing("soap", mass=True, adjectives=("liquid",)),
    Thing("banana", adjectives=("ripe",)),
    Thing("orange", adjectives=("big",)),
    Thing("sandwich", adjectives=("cheese", "ham")),
    Thing("letter", adjectives=("blue",)),
    Thing("tablet", adjectives=("black", "small"), states=("charged",)),
    Thing("headphones", plural=True, adjectives=("black", "white", "wireless")),
    Thing("backpack", adjectives=("red", "black", "school")),
    Thing("jacket", adjectives=("black", "warm", "rain")),
    Thing("box", adjectives=("small", "cardboard", "big"), states=("empty", "full")),
    Thing("basket", adjectives=("laundry", "small"), states=("empty", "full")),
    Thing("candle", adjectives=("white", "red")),
    Thing("ball", adjectives=("red", "tennis")),
    Thing("hairbrush", adjectives=("black",)),
)
"""Portable objects: what the robot brings, takes, places and searches for."""

SURFACES: tuple[Thing, ...] = (
    Thing("table", prep="on", adjectives=("kitchen", "coffee", "dining", "small")),
    Thing("kitchen table", prep="on"),
    Thing("counter", prep="on", adjectives=("kitchen",)),
    Thing("coffee table", prep="on"),
    Thing("sofa", prep="on"),
    Thing("couch", prep="on"),
    Thing("bookshelf", prep="on"),
    Thing("shelf", prep="on", adjectives=("top", "bottom", "bathroom")),
    Thing("desk", prep="on"),
    Thing("bedside table", prep="on"),
    Thing("nightstand", prep="on"),
    Thing("shoe rack", prep="on"),
    Thing("windowsill", prep="on"),
    Thing("bed", prep="on"),
    Thing("armchair", prep="on"),
    Thing("dresser", prep="on"),
    Thing("bench", prep="on"),
    Thing("floor", prep="on"),
    Thing("chair", prep="on"),
    Thing("tray", prep="on"),
    Thing("coat rack", prep="on"),
)
"""Places things stand on ("on the desk")."""

DESTINATIONS: tuple[Thing, ...] = tuple(
    s for s in SURFACES if s.noun in ("table", "kitchen table", "counter", "coffee table", "desk", "bedside table", "sofa", "bed")
)
"""Surfaces one carries things to ("bring it to the desk")."""

CONTAINERS: tuple[Thing, ...] = (
    Thing("fridge", openable=True, states=("open", "closed")),
    Thing("cupboard", openable=True, states=("open", "closed")),
    Thing("drawer", openable=True, adjectives=("kitchen", "top", "bottom", "desk"), states=("open", "closed")),
    Thing("kitchen drawer", openable=True, states=("open", "closed")),
    Thing("wardrobe", openable=True, states=("open", "closed")),
    Thing("closet", openable=True, states=("open", "closed")),
    Thing("cabinet", openable=True, adjectives=("medicine", "bathroom"), states=("open", "closed")),
    Thing("medicine cabinet", openable=True, states=("open", "closed")),
    Thing("pantry", openable=True, states=("open", "closed")),
    Thing("sink"),
    Thing("laundry basket"),
    Thing("toolbox", openable=True, states=("open", "closed")),
    Thing("dishwasher", openable=True, states=("open", "closed")),
    Thing("microwave", openable=True, states=("open", "closed")),
    Thing("oven", openable=True, states=("open", "closed")),
    Thing("bag", adjectives=("shopping", "red")),
)
"""Places things are inside ("in the fridge"); some can be opened and closed."""

ROOMS: tuple[Thing, ...] = (
    Thing("kitchen"),
    Thing("living room"),
    Thing("lounge"),
    Thing("bedroom", adjectives=("small", "guest")),
    Thing("bathroom"),
    Thing("hallway"),
    Thing("hall"),
    Thing("dining room"),
    Thing("office"),
    Thing("study"),
    Thing("garage"),
    Thing("garden"),
    Thing("laundry room"),
    Thing("basement"),
    Thing("nursery"),
    Thing("guest room"),
    Thing("balcony", prep="on"),
)
"""Rooms the robot can go to and search."""

APPLIANCES: tuple[Thing, ...] = (
    Thing("tv", states=("on", "off")),
    Thing("television", states=("on", "off")),
    Thing("lamp", adjectives=("desk", "reading", "bedside", "floor"), states=("on", "off")),
    Thing("kettle", states=("on", "off")),
    Thing("radio", adjectives=("kitchen", "old"), states=("on", "off")),
    Thing("fan", adjectives=("ceiling", "small"), states=("on", "off")),
    Thing("light", adjectives=("hallway", "kitchen", "ceiling", "porch", "bathroom"), states=("on", "off")),
    Thing("lights", plural=True, adjectives=("kitchen", "garden", "bedroom", "christmas"), states=("on", "off")),
    Thing("heater", adjectives=("electric", "small"), states=("on", "off")),
    Thing("air conditioner", states=("on", "off")),
    Thing("coffee machine", states=("on", "off")),
    Thing("stove", states=("on", "off")),
    Thing("iron", states=("on", "off")),
    Thing("computer", states=("on", "off")),
    Thing("printer", states=("on", "off")),
    Thing("toaster", states=("on", "off")),
    Thing("washing machine", states=("on", "off")),
    Thing("vacuum cleaner", states=("on", "off")),
    Thing("hair dryer", states=("on", "off")),
    Thing("speaker", adjectives=("smart", "bluetooth"), states=("on", "off")),
    Thing("music", mass=True, states=("on", "off")),
    Thing("dishwasher", states=("on", "off")),
)
"""Things with an operational state (switching; check_state on/off)."""

OPENABLES: tuple[Thing, ...] = tuple(c for c in CONTAINERS if c.openable) + (
    Thing("door", adjectives=("front", "back", "bedroom", "kitchen", "bathroom"), states=("open", "closed")),
    Thing("front door", states=("open", "closed")),
    Thing("window", adjectives=("kitchen", "bedroom", "big", "small"), states=("open", "closed")),
    Thing("windows", plural=True, states=("open", "closed")),
    Thing("curtains", plural=True, adjectives=("bedroom", "living room"), states=("open", "closed")),
    Thing("blinds", plural=True, states=("open", "closed")),
    Thing("garage door", states=("open", "closed")),
    Thing("gate", adjectives=("garden",), states=("open", "closed")),
)
"""Things the robot can open and close."""

PEOPLE: tuple[str, ...] = ("Anna", "Tom", "grandma", "Maria", "David", "dad", "mom", "Grandpa", "Lucy", "Ben")
"""People other than the user; the user is "me"."""

POSSESSORS: tuple[str, ...] = ("my", "my", "your", "Anna's", "Tom's", "grandma's", "his", "her", "our")
"""Possessive determiners and names for themes ("my keys", "Anna's phone")."""

DIRECTIONS: tuple[str, ...] = ("left", "right", "around", "back")

MANNERS: tuple[str, ...] = ("carefully", "quickly", "slowly", "gently", "quietly")

CONTEXT_SENTENCES: tuple[str, ...] = (
    "I left my keys in the car this morning.",
    "It's getting a bit cold in here.",
    "Anna is coming over for dinner tonight.",
    "We had a long day today.",
    "I put the milk back in the fridge an hour ago.",
    "Tom turned on the tv before he left.",
    "I opened the kitchen window earlier.",
    "The kids were playing in the living room all afternoon.",
    "My back hurts a little today.",
    "I think I dropped something in the hallway yesterday.",
    "Grandma brought some cookies last week.",
    "I'm expecting a parcel this afternoon.",
    "The cleaner was here on Monday.",
    "I was reading in the bedroom before lunch.",
    "It was raining all morning.",
    "I'm going to take a nap soon.",
    "Tom borrowed my charger last night.",
    "We moved the bookshelf last month.",
    "I usually keep the spare keys somewhere in the kitchen.",
    "The power went out for a minute this morning.",
    "My friends are coming in an hour.",
    "I just got back from the shop.",
    "I brought the shopping in an hour ago.",
    "Somebody left the lights on all night.",
    "Anna switched off the heating before she went out.",
    "I found my glasses in the bathroom yesterday.",
    "The baby is sleeping upstairs.",
    "We are having guests for lunch.",
    "I have a meeting in ten minutes.",
    "Tom always forgets where he puts things.",
    "The kitchen is a bit of a mess today.",
    "I closed all the windows when the storm started.",
    "My phone battery died this afternoon.",
    "The fridge was making a strange noise earlier.",
    "I took my medicine after breakfast.",
    "Grandma likes her tea very hot.",
    "I am not feeling very well today.",
    "The remote was under the sofa last time.",
    "Dad fixed the lamp last weekend.",
    "It is really sunny outside.",
)
"""Sentences that only give context: no task, even where a task word occurs (docs/interpretation.md)."""


@dataclass(frozen=True)
class Verb:
    """A task-evoking verb: its base form, its -ing form, and a particle that stays out of the LU."""

    base: str
    ing: str
    particle: str = ""


def verb(base: str, ing: str | None = None, particle: str = "") -> Verb:
    """A Verb with a regular -ing form unless one is given."""
    return Verb(base, ing or (base[:-1] + "ing" if base.endswith("e") else base + "ing"), particle)


MOTION_VERBS = (verb("go", "going"), verb("head"), verb("move"), verb("walk"), verb("come", "coming"), verb("return"), verb("navigate", "navigating"), verb("proceed"))
BRINGING_VERBS = (verb("bring"), verb("fetch"), verb("get", "getting"), verb("grab", "grabbing"))
GIVING_VERBS = (verb("give", "giving"), verb("hand"), verb("pass"), verb("deliver"), verb("bring"))
CARRYING_VERBS = (verb("carry"), verb("bring"), verb("move"))
TAKING_VERBS = (verb("take", "taking"), verb("grab", "grabbing"), verb("collect"), verb("pick", "picking", "up"), verb("remove", "removing"))
PLACING_VERBS = (verb("put", "putting"), verb("place", "placing"), verb("leave", "leaving"), verb("set", "setting"), verb("drop", "dropping"), verb("store", "storing"), verb("hang"), verb("throw"))
SEARCHING_VERBS = (verb("find"), verb("look", particle="for"), verb("search", particle="for"), verb("locate", "locating"), verb("hunt", particle="for"))
AREA_SEARCH_VERBS = (verb("search"), verb("check"), verb("look", particle="in"))
SWITCHING_VERBS = (verb("turn"), verb("switch"), verb("turn"), verb("switch"), verb("power"))
START_STOP_VERBS = (verb("start"), verb("stop", "stopping"))
STARTABLE: frozenset[str] = frozenset({"dishwasher", "washing machine", "music", "vacuum cleaner", "fan", "coffee machine", "kettle", "radio", "computer", "printer"})
"""Appliances one can "start" and "stop" as well as switch."""
OPENING_VERBS = (verb("open"),)
HANGABLE: frozenset[str] = frozenset({"jacket", "scarf", "towel", "umbrella", "backpack", "bag"})
"""Things one "hangs" somewhere."""
CLOSING_VERBS = (verb("close", "closing"), verb("shut", "shutting"))
CHECK_VERBS = (verb("check"), verb("see", "seeing"), verb("verify", "verifying"))


def _homes(groups: dict[tuple[str, ...], tuple[str, ...]]) -> dict[str, tuple[str, ...]]:
    return {thing: places for things, places in groups.items() for thing in things}


HOMES: dict[str, tuple[str, ...]] = _homes(
    {
        ("mug", "cup", "plate", "bowl", "spoon"): (
            "kitchen table", "counter", "cupboard", "sink", "dishwasher", "table", "kitchen drawer", "kitchen", "coffee table",
        ),
        ("milk", "juice", "sandwich", "orange", "apple", "banana"): ("fridge", "counter", "kitchen table", "pantry", "kitchen", "bag"),
        ("water bottle", "bottle"): ("counter", "fridge", "desk", "kitchen table", "bag", "bedside table"),
        ("coffee", "tea"): ("counter", "kitchen table", "microwave", "desk", "coffee table", "kitchen"),
        ("glasses", "spectacles", "phone", "tablet", "headphones"): (
            "bedside table", "nightstand", "desk", "sofa", "couch", "coffee table", "armchair", "bed", "bag", "bedroom",
        ),
        ("keys", "wallet", "umbrella"): ("shoe rack", "hallway", "hall", "bag", "counter", "drawer", "coat rack", "dresser"),
        ("pen", "notebook", "book", "letter", "newspaper", "magazine", "laptop", "charger"): (
            "desk", "bookshelf", "shelf", "coffee table", "drawer", "office", "study", "sofa", "bedside table", "kitchen table",
        ),
        ("remote", "remote control"): ("coffee table", "sofa", "couch", "armchair", "living room", "lounge", "shelf"),
        ("towel", "soap", "toothbrush", "hairbrush"): ("shelf", "bathroom", "cabinet", "sink", "laundry basket", "dresser"),
        ("medicine", "pills"): ("cabinet", "medicine cabinet", "bedside table", "nightstand", "kitchen drawer", "bathroom"),
        ("socks", "slippers", "scarf", "jacket"): ("wardrobe", "closet", "dresser", "laundry basket", "shoe rack", "hallway", "bed", "chair"),
        ("blanket", "pillow"): ("sofa", "couch", "bed", "wardrobe", "closet", "armchair", "bedroom"),
        ("scissors", "candle", "box", "basket", "ball", "backpack"): ("drawer", "shelf", "garage", "cupboard", "hallway", "floor", "closet", "garden"),
    }
)
"""Where each kind of object is usually kept, so that most generated places are plausible."""
