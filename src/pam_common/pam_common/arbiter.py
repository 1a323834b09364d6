"""One owner of the valve (ros2_control's claimed command interface), no rclpy.

The executor of valve commands (sim_node, driver_node) takes them from one
source: the one its ``command_source`` parameter names, or else the first
that claims it. Commands from any other source are refused and counted; an
owner silent for ``release_after`` gives the valve up, so that a restarted
controller can claim it. A command that answers a sample more than
``max_age`` samples older than the newest is refused as stale: applying it
would act on a state long gone; one that answers a sample newer than the
newest sent answers another stream of samples (a second sim or driver in
the same ROS domain, or one that restarted) and is refused as unknown.
"""

from __future__ import annotations

REFUSALS = ('foreign', 'stale', 'unknown', 'hosted')
# /pam/valve_owner of an executor that hosts its controller: '<its name> (hosted)'
HOSTED_OWNER_SUFFIX = ' (hosted)'


def holds_on_hold_voltage(sample: int, answered: int, hold_after: int) -> bool:
    """The executors' rule for ValveCommand.hold_voltage (sim_node, driver_node):
    the period after ``sample`` takes the last command's hold voltage once
    ``hold_after`` samples (> 0) since the one it answers have had no newer answer."""
    return hold_after > 0 and sample - answered >= hold_after


def hosted_owner(executor_name: str) -> str:
    """What an executor that hosts its controller latches on /pam/valve_owner from
    its start: no command from the topic is taken."""
    return executor_name + HOSTED_OWNER_SUFFIX


class CommandArbiter:
    def __init__(
        self, named: str = '', release_after: float = 1.0, max_age: int = 20, hosted: bool = False
    ):
        self.named = named
        self.owner = named or None
        self.release_after = release_after
        self.max_age = int(max_age)
        self.hosted = hosted
        self.last_seen = None
        self.refused = {k: 0 for k in REFUSALS}
        self.last_refused = ''  # who was refused last, and why
        self._announced = None

    @classmethod
    def from_params(cls, params: dict, rate: float, hosted: bool) -> 'CommandArbiter':
        """From a host's host_params() (command_source, owner_timeout, command_max_age)."""
        return cls(
            params['command_source'],
            params['owner_timeout'],
            max(1, round(params['command_max_age'] * rate)),
            hosted=hosted,
        )

    def accept(
        self, source: str, answered_sequence: int, newest_sequence: int, now: float
    ) -> str | None:
        """None to apply the command, else the reason it is refused (counted)."""
        if self.hosted:
            return self._refuse(
                'hosted',
                source,
                'the controller runs inside this node '
                '(controller:=hosted); /pam/valve_command is not taken',
            )
        if (
            self.owner is not None
            and not self.named
            and self.last_seen is not None
            and now - self.last_seen > self.release_after
        ):
            self.owner = None  # the owner went quiet: free again
        if self.owner is None:
            self.owner = source
        if source != self.owner:
            return self._refuse(
                'foreign', source, f'the valve takes commands from {self.owner!r} only'
            )
        self.last_seen = now
        if answered_sequence and newest_sequence - answered_sequence > self.max_age:
            return self._refuse(
                'stale',
                source,
                f'it answers sample {answered_sequence}, '
                f'{newest_sequence - answered_sequence} samples old (limit '
                f'{self.max_age})',
            )
        if answered_sequence > newest_sequence:
            return self._refuse(
                'unknown',
                source,
                f'it answers sample {answered_sequence}, and the newest sample sent is '
                f'{newest_sequence}: an answer to another source of samples',
            )
        return None

    def owner_change(self) -> str | None:
        """The owner, when it changed since the last call (to publish it); else None."""
        if self.owner == self._announced:
            return None
        self._announced = self.owner
        return self.owner or ''

    def _refuse(self, kind: str, source: str, why: str) -> str:
        self.refused[kind] += 1
        self.last_refused = f'{source!r}: {why}'
        return why
