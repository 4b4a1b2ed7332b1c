<?xml version="1.0"?>
<!-- fuzz_mutate seed: Scalar, Vector and Quaternion data targets with KinematicMatch fitness, a
     PIDTargetMatch controller and a Torque reporter. -->
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10"
 ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="false" BMR="0"
 TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0"
 DistanceTravelledBodyID="Arm" FitnessType="KinematicMatch"/>
<BODY ID="Ball" Mass="5" MOI="0.05 0.05 0.05 0 0 0" Position="0 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Ball" Body2ID="World"/>
<BODY ID="Arm" Mass="1" MOI="0.001 0.01 0.01 0 0 0" Position="0.15 0 1" Quaternion="1 0 0 0"
 LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Elbow" Type="Hinge" Body1ID="Arm" Body2ID="Ball" HingeAnchor="World 0 0 1" HingeAxis="World 0 -1 0"
 ParamLoStop="-1" ParamHiStop="1"/>
<MUSCLE ID="Flexor" Type="MinettiAlexander" Strap="TwoPoint" OriginBodyID="Ball" Origin="Ball 0 0 0.3"
 InsertionBodyID="Arm" Insertion="Arm -0.05 0 0" PCA="0.001" FibreLength="0.2" ForcePerUnitArea="300000"
 VMaxFactor="8" ActivationK="0.17"/>
<REPORTER ID="Moment" Type="Torque" BodyID="Arm" MuscleID="Flexor" PivotPoint="World 0 0 1" Axis="World 0 1 0"/>
<REPORTER ID="Hand" Type="Position" BodyID="Arm" Position="Arm 0.1 0 0" Quaternion="Arm 1 0 0 0"/>
<DATATARGET ID="Lift" Type="Scalar" TargetID="Elbow" DataType="Angle" TargetTimes="0 0.01 0.02" TargetValues="0.3 0.3 0.2"/>
<DATATARGET ID="Height" Type="Scalar" TargetID="Arm" DataType="ZP" Intercept="2" Slope="3"
 TargetTimes="0.01 0.02" TargetValues="0.99 0.97" MatchType="Square" AbortThreshold="-1e6"/>
<DATATARGET ID="Where" Type="Vector" TargetID="Hand" Intercept="0" Slope="1"
 TargetTimes="0.005 0.015" TargetValues="0.25 0 1 0.25 0 0.99"/>
<DATATARGET ID="Turn" Type="Quaternion" TargetID="Arm" Intercept="0" Slope="1"
 TargetTimes="0.01" TargetValues="0d 0 0 1"/>
<DATATARGET ID="Spend" Type="Scalar" DataType="MetabolicEnergy" TargetTimes="0.02" TargetValues="0"/>
<CONTROLLER ID="Pid" Type="PIDTargetMatch" MuscleID="Flexor" DataTargetID="Lift" Kp="2" Ki="0.5" Kd="0.05"/>
<DRIVER ID="Gain" Type="Fixed" TargetID="Pid" Value="0.01"/>
</GAITSYMODE>
