<library path="lib/libomni_nav_move_base_plugins">
  <class name="omni_nav/OmniLocalPlanner" type="omni_nav::OmniLocalPlanner" base_class_type="nav_core::BaseLocalPlanner">
    <description>
      omni_nav's spatial horizon, VFH filter and PID position controller (thesis chapters 5-6)
      as a move_base local planner for omnidirectional robots; the algorithms are omni_nav.core (Python, in process).
    </description>
  </class>
  <class name="omni_nav/OmniGlobalPlanner" type="omni_nav::OmniGlobalPlanner" base_class_type="nav_core::BaseGlobalPlanner">
    <description>
      omni_nav's footprint-aware global planner (omni_nav.core.planner) on move_base's global costmap.
    </description>
  </class>
</library>
