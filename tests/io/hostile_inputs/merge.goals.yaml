<<: {goals: [{type: joint_centre}]}
