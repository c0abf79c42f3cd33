"""A stub robot: decomplex_bt's skills served from plain Python dictionaries, no simulator (docs/skill-server.md).
Start `decomplex-bt serve --no-world --world apartment`, then `python examples/stub_robot.py --world apartment`."""

import argparse
import signal

from decomplex_bt.contract.keys import DEFAULT_ROBOT
from decomplex_bt.contract.world import load_world
from decomplex_bt.skillserver import SkillFailed, SkillServer
from decomplex_bt.transport.session import DEFAULT_ENDPOINT, add_session_arguments, open_session, options_from_args


def serve(session, world, robot=DEFAULT_ROBOT) -> SkillServer:
    """A SkillServer acting on dictionaries made from the world file (its ``actually:`` is the truth)."""
    me = {"at": world.robot_at, "holding": None}
    where = {o.name: o.actually or (("on", o.on) if o.on else ("in", o.inside or o.room)) for o in world.objects.values()}
    where = {name: spot for name, spot in where.items() if spot[0] != "nowhere"}  # name -> (relation, place)
    opened = {p.name: bool(p.open) for p in world.places.values() if p.openable}
    powered = {o.name: bool(o.powered) for o in world.objects.values() if o.switchable}

    def state():  # the world/state message: what planning and `success` are checked against
        objects = {n: {rel: at, **({"powered": powered[n]} if n in powered else {})} for n, (rel, at) in where.items()}
        return {"robot": dict(me), "objects": objects, "places": {n: {"open": v} for n, v in opened.items()}}

    def need(ok, why):  # refuse the skill: its reply is a failure saying why
        if not ok:
            raise SkillFailed(why)
    def reach(place, doing):  # at the place, or in the room that is the place
        room = place in world.places and world.places[place].is_room and world.room_of(me["at"]) == place
        need(me["at"] == place or room, f"cannot {doing}: the robot is at the {me['at']}, not at the {place}")
    def visible(obj, place):  # lying at the place, or anywhere in that room but in a closed container
        rel, at = where.get(obj, ("nowhere", ""))
        if rel in ("holder", "nowhere") or at == place:
            return at == place
        return world.places[place].is_room and opened.get(at, True) and world.room_of(at) == place

    server = SkillServer(session, robot=robot, state=state)

    @server.skill("navigate")
    def navigate(run, target):
        need(world.has(target), f"there is no place called {target!r}")
        run.wait(0.05)  # the drive; a cancel or the request's timeout wakes it and stops the robot where it is
        run.check_cancelled()
        me["at"] = world.people[target].at if target in world.people else world.room_of(target) if target in world.objects else target

    @server.skill("pick")
    def pick(run, obj, place):
        need(me["holding"] is None, f"cannot pick the {obj}: the gripper already holds the {me['holding']}")
        reach(place, f"pick the {obj}")
        need(visible(obj, place) and opened.get(where[obj][1]) is not False, f"the {obj} is not at the {place}")
        where[obj], me["holding"] = ("holder", "robot"), obj

    def put(obj, place, relation, onto=None):  # place_on, place_in and hand_over (onto a person)
        need(me["holding"] == obj and opened.get(place) is not False, f"cannot put the {obj} {relation} the {place}")
        reach(place, f"put the {obj} {relation} the {place}")
        where[obj], me["holding"] = (relation, onto or place), None

    def turn(table, name, value):  # open / close a place, switch an appliance on / off
        need(name in table, f"{name} cannot be opened, closed or switched")
        reach(name if table is opened else where[name][1], f"change the {name}")
        table[name] = value

    for name, handler in {"place_on": lambda run, obj, surface: put(obj, surface, "on"),
                          "place_in": lambda run, obj, container: put(obj, container, "in"),
                          "hand_over": lambda run, obj, person: put(obj, world.people[person].at, "holder", person),
                          "open": lambda run, place: turn(opened, place, True),
                          "close": lambda run, place: turn(opened, place, False),
                          "switch_on": lambda run, appliance: turn(powered, appliance, True),
                          "switch_off": lambda run, appliance: turn(powered, appliance, False)}.items():
        server.add_skill(name, handler)

    @server.skill("search")
    def search(run, obj, place):  # a condition skill: its handler returns the outcome
        reach(place, f"search the {place}")
        return opened.get(place) is not False and (me["holding"] == obj or visible(obj, place))

    @server.skill("check", instant=True)  # answered from memory at once: never makes the robot busy
    def check(run, subject, relation, value):
        if (subject in opened or subject in powered) and value in ("open", "closed", "on", "off"):
            return opened.get(subject, powered.get(subject)) == (value in ("open", "on"))
        rel, at = where.get(subject, ("nowhere", ""))
        if relation == "state":
            return rel != "nowhere" and value in world.objects[subject].states
        room = relation == "in" and value in world.places and world.places[value].is_room
        return (rel, at) == (relation, value) or (room and rel in ("on", "in") and world.room_of(at) == value)

    return server


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description="Serve the skills of a stub robot (dictionaries, no simulator).")
    parser.add_argument("--world", "-w", default="apartment", help="world file or shipped world name")
    parser.add_argument("--robot", default=DEFAULT_ROBOT, help="the robot's name in the key space")
    add_session_arguments(parser, connect_default=[DEFAULT_ENDPOINT])
    args = parser.parse_args()
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})  # taken by sigwait below
    with open_session(options_from_args(args)) as session, serve(session, load_world(args.world), args.robot):
        print(f"stub robot {args.robot} ready", flush=True)
        signal.sigwait({signal.SIGINT, signal.SIGTERM})
