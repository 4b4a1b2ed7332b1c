<?xml version="1.0"?>
<GAITSYMODE>
<IOCONTROL OldStyleInputs="false"/>
<GLOBAL GravityVector="0 0 -9.81" IntegrationStepSize="1e-4" ERP="0.2" CFM="1e-10" ContactMaxCorrectingVel="100" ContactSurfaceLayer="0.001" AllowInternalCollisions="true" BMR="1" TimeLimit="0" MechanicalEnergyLimit="0" MetabolicEnergyLimit="0" StepType="QuickStep" DistanceTravelledBodyID="Ball" FitnessType="DistanceTravelled"/>
<ENVIRONMENT Plane="0 0 1 0"/>
<BODY ID="Ball" Mass="1.2" MOI="0.016 0.016 0.0006 0 0 0" Quaternion="30d 0 1 0" Position="World 0 0 1.2 0 0 0.2" LinearVelocity="0 0 0" AngularVelocity="0 0 0" PositionLowBound="-10 -10 -1" PositionHighBound="10 10 10" LinearVelocityLowBound="-100 -100 -100" LinearVelocityHighBound="100 100 100"/>
<JOINT ID="Shoulder" Type="Hinge" Body1ID="World" Body2ID="Ball" HingeAnchor="World 0 0 1.2" HingeAxis="World 0 1 0" ParamLoStop="-1000" ParamHiStop="1000" LoStopTorqueLimit="-1000" HiStopTorqueLimit="1000" StopTorqueWindow="1000000000"/>
<BODY ID="Lower" Mass="0.8" MOI="0.0082 0.0082 0.0004 0.0002 0 0" Quaternion="Ball -50d 0 1 0" Position="Ball 0 0 -0.2 0 0 0.175" LinearVelocity="0 0.3 0" AngularVelocity="0.5 0 0"/>
<JOINT ID="Elbow" Type="Ball" Body1ID="Ball" Body2ID="Lower" BallAnchor="Ball 0 0 -0.2"/>
<BODY ID="Slide" Mass="0.3" MOI="0.001 0.001 0.001 0 0 0" Quaternion="Lower 1 0 0 0" Position="Lower 0.05 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Rail" Type="Slider" Body1ID="Lower" Body2ID="Slide" SliderAxis="Lower 0 0 1" ParamLoStop="-0.1" ParamHiStop="0.1"/>
<MARKER ID="Mark" BodyID="Lower" Position="Lower 0 0.1 0" Quaternion="Lower 1 0 0 0"/>
<GEOM ID="Knob" Type="Sphere" BodyID="Slide" Position="Slide 0 0 0" Quaternion="Slide 1 0 0 0" Radius="0.02"/>
<REPORTER ID="Tip" Type="Position" BodyID="Lower" Position="Lower 0 0 -0.175" Quaternion="Lower 1 0 0 0"/>
<BODY ID="Spinner" Mass="1" MOI="0.2 0.2 0.1 0 0 0" Quaternion="1 0 0 0" Position="1 0 1" LinearVelocity="0 0 0" AngularVelocity="0 0 3"/>
<JOINT ID="Limit" Type="AMotor" Body1ID="Spinner" Body2ID="World" Axis="World 0 0 1" ParamLoStop="-0.4" ParamHiStop="0.4"/>
<JOINT ID="Brake" Type="AMotor" Body1ID="Spinner" Body2ID="World" Axis="World 0 0 1" MaxTorque="0.5" TargetVelocity="0"/>
<JOINT ID="Spin" Type="Ball" Body1ID="Spinner" Body2ID="World" BallAnchor="World 1 0 1"/>
<BODY ID="Cross" Mass="1" MOI="0.02 0.02 0.005 0 0 0" Quaternion="1 0 0 0" Position="-1 0 0.7" LinearVelocity="-0.9 0.6 0" AngularVelocity="2 3 0"/>
<JOINT ID="Gimbal" Type="Universal" Body1ID="Cross" Body2ID="World" UniversalAnchor="World -1 0 1" UniversalAxis1="World 1 0 0" UniversalAxis2="World 0 1 0"/>
<GEOM ID="Tube" Type="CappedCylinder" BodyID="Cross" Position="Cross 0 0 -0.1" Quaternion="Cross 1 0 0 0" Radius="0.05" Length="0.2" Mu="0.5" Bounce="0.2"/>
<BODY ID="Box" Mass="1" MOI="0.01 0.01 0.01 0 0 0" Position="0 1 0.06" Quaternion="10d 1 0 0" LinearVelocity="0.5 0 0" AngularVelocity="0 0 0"/>
<GEOM ID="Block" Type="Box" BodyID="Box" Position="Box 0 0 0" Quaternion="Box 1 0 0 0" Dimensions="0.2 0.2 0.1" Mu="0.8"/>
<BODY ID="Hop" Mass="2" MOI="0.008 0.008 0.008 0 0 0" Position="0 -1 0.3" Quaternion="1 0 0 0" LinearVelocity="1 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Sky" Type="FloatingHinge" Body1ID="Hop" Body2ID="World" FloatingHingeAxis="World 0 1 0"/>
<GEOM ID="Foot" Type="Sphere" BodyID="Hop" Position="Hop 0 0 0" Quaternion="Hop 1 0 0 0" Radius="0.1" SpringConstant="10000" DampingConstant="100"/>
<REPORTER ID="Toe" Type="SwingClearanceAbort" BodyID="Hop" Position="Hop 0 0 -0.02" HeightThreshold="0.04" VelocityThreshold="5" DirectionAxis="World 1 0 0" UpAxis="Z"/>
<BODY ID="Welded" Mass="0.5" MOI="0.005 0.006 0.002 0 0 0" Position="1 1 1" Quaternion="1 0 0 0" LinearVelocity="0 0 0" AngularVelocity="0 0 0"/>
<JOINT ID="Weld" Type="Fixed" Body1ID="Welded" Body2ID="World"/>
</GAITSYMODE>
